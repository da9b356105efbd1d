//! pgagen bench: the Rust rows (driven by bench/harness.py, which writes pga3df.rs and
//! pga3dd.rs beside this file).  `bench N REPS` prints one JSON object per row and line,
//! like the C program: every row of both scalar types is warmed up, then timed REPS times
//! interleaved; each sample repeats the row until 2^20 elements were processed.
#![allow(non_snake_case)]
#[path = "pga3df.rs"]
mod pga3df;
#[path = "pga3dd.rs"]
mod pga3dd;

use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Every allocation of a page or more starts at its own offset within a 4 KiB page (a
/// multiple of 64 bytes, 13 cache lines apart), as the C program's arrays do: a load of one
/// stream and a store of another never share their low 12 address bits (no 4K aliasing).
struct Placed;
static NEXT: AtomicUsize = AtomicUsize::new(0);
const PAGE: usize = 4096;

unsafe impl GlobalAlloc for Placed {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if layout.size() < PAGE || layout.align() > 64 {
            return System.alloc(layout);
        }
        let k = NEXT.fetch_add(1, Ordering::Relaxed);
        let offset = 64 + (k * 13 * 64) % PAGE;         // room for the base pointer below
        let base = System.alloc(Layout::from_size_align_unchecked(layout.size() + PAGE + 64, PAGE));
        if base.is_null() {
            return base;
        }
        let p = base.add(offset);
        (p as *mut *mut u8).sub(1).write(base);
        p
    }
    unsafe fn dealloc(&self, p: *mut u8, layout: Layout) {
        if layout.size() < PAGE || layout.align() > 64 {
            return System.dealloc(p, layout);
        }
        let base = (p as *mut *mut u8).sub(1).read();
        System.dealloc(base, Layout::from_size_align_unchecked(layout.size() + PAGE + 64, PAGE));
    }
}

#[global_allocator]
static ALLOCATOR: Placed = Placed;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 * (2.0 / 9007199254740992.0) - 1.0
    }
}

/// (row, form, scalar, marker id, the timed work)
type Row = (&'static str, &'static str, &'static str, u32, Box<dyn FnMut() -> f64>);

/// A marker instruction around a row's work, `nopl ID(%rax)` before it and `nopw ID(%rax)`
/// after it: bench/insns.py finds the row's hot loop between the two in the binary.
macro_rules! mark {
    (begin, $id:expr) => { unsafe { std::arch::asm!("nop dword ptr [rax + {id}]", id = const $id,
                                                    options(nostack, preserves_flags)) } };
    (end, $id:expr) => { unsafe { std::arch::asm!("nop word ptr [rax + {id}]", id = const $id,
                                                  options(nostack, preserves_flags)) } };
}

macro_rules! rows {
    ($m:ident, $t:ty, $scalar:expr, $base:expr, $n:expr, $out:expr) => {{
        use $m::*;
        let n: usize = $n;
        let mut rng = Rng(12345);
        let mut motor = |rng: &mut Rng| -> Motor {
            let (ax, ay, az) = (rng.next(), rng.next(), rng.next());
            let an = (ax * ax + ay * ay + az * az).sqrt() + 1e-9;
            let phi = rng.next() * 0.3;
            let (c, s) = ((phi / 2.0).cos(), (phi / 2.0).sin());
            let r = Motor { s: c as $t, e23: (s * ax / an) as $t, e31: (s * ay / an) as $t,
                            e12: (s * az / an) as $t, ..Default::default() };
            let t = Motor { s: 1.0, e01: (rng.next() / 2.0) as $t, e02: (rng.next() / 2.0) as $t,
                            e03: (rng.next() / 2.0) as $t, ..Default::default() };
            gp_motor_motor(r, t)
        };
        let m0 = motor(&mut rng);
        let mut ms = Vec::with_capacity(n);
        let mut ma = Vec::with_capacity(n);
        let mut mb = Vec::with_capacity(n);
        let mut pts = Vec::with_capacity(n);
        let mut lines = Vec::with_capacity(n);
        let mut planes = Vec::with_capacity(n);
        for _ in 0..n {
            ms.push(motor(&mut rng));
            ma.push(motor(&mut rng));
            mb.push(motor(&mut rng));
            pts.push(Point { e123: 1.0, e032: rng.next() as $t, e013: rng.next() as $t,
                             e021: rng.next() as $t });
            lines.push(Line { e23: rng.next() as $t, e31: rng.next() as $t, e12: rng.next() as $t,
                              e01: rng.next() as $t, e02: rng.next() as $t, e03: rng.next() as $t });
            planes.push(Plane { e0: rng.next() as $t, e1: rng.next() as $t, e2: rng.next() as $t,
                                e3: rng.next() as $t });
        }
        let base = Point { e123: 1.0, ..Default::default() };
        let o = motor_on_unit_point(m0, base);
        let mut a = [0.0 as $t; 12];
        a[3] = o.e032; a[7] = o.e013; a[11] = o.e021;
        for k in 0..3 {
            let c = Point { e123: 1.0, e032: (k == 0) as i32 as $t, e013: (k == 1) as i32 as $t,
                            e021: (k == 2) as i32 as $t };
            let q = motor_on_unit_point(m0, c);
            a[k] = q.e032 - a[3]; a[4 + k] = q.e013 - a[7]; a[8 + k] = q.e021 - a[11];
        }
        let xs: Vec<$t> = pts.iter().map(|p| p.e032).collect();
        let ys: Vec<$t> = pts.iter().map(|p| p.e013).collect();
        let zs: Vec<$t> = pts.iter().map(|p| p.e021).collect();
        let (mut ox, mut oy, mut oz) = (vec![0.0 as $t; n], vec![0.0 as $t; n], vec![0.0 as $t; n]);
        let rows: &mut Vec<Row> = $out;
        rows.push(("affine_soa", "hand-soa", $scalar, $base + 1, Box::new(move || {
            mark!(begin, $base + 1);
            for ((((x, y), z), (o1, o2)), o3) in xs.iter().zip(&ys).zip(&zs)
                .zip(ox.iter_mut().zip(oy.iter_mut())).zip(oz.iter_mut()) {
                *o1 = a[0] * x + a[1] * y + a[2] * z + a[3];
                *o2 = a[4] * x + a[5] * y + a[6] * z + a[7];
                *o3 = a[8] * x + a[9] * y + a[10] * z + a[11];
            }
            mark!(end, $base + 1);
            black_box(&ox); black_box(&oy); black_box(&oz);
            (ox[n / 2] + oz[n - 1]) as f64
        })));
        let (p1, mut po1) = (pts.clone(), vec![Point::default(); n]);
        rows.push(("points_batch", "aos", $scalar, $base + 2, Box::new(move || {
            mark!(begin, $base + 2);
            motor_on_unit_point_batch(m0, &p1, &mut po1);
            mark!(end, $base + 2);
            black_box(&po1);
            (po1[n / 2].e032 + po1[n - 1].e021) as f64
        })));
        let (p2, mut po2) = (pts.clone(), vec![Point::default(); n]);
        rows.push(("points_single", "aos", $scalar, $base + 3, Box::new(move || {
            mark!(begin, $base + 3);
            for (o, p) in po2.iter_mut().zip(&p2) { *o = motor_on_unit_point(m0, *p); }
            mark!(end, $base + 3);
            black_box(&po2);
            (po2[n / 2].e032 + po2[n - 1].e021) as f64
        })));
        let (p3, ms3, mut po3) = (pts.clone(), ms.clone(), vec![Point::default(); n]);
        rows.push(("motor_per_point", "aos", $scalar, $base + 4, Box::new(move || {
            mark!(begin, $base + 4);
            for ((o, p), m) in po3.iter_mut().zip(&p3).zip(&ms3) { *o = motor_on_unit_point(*m, *p); }
            mark!(end, $base + 4);
            black_box(&po3);
            (po3[n / 2].e032 + po3[n - 1].e021) as f64
        })));
        let (a4, b4, mut mo4) = (ma.clone(), mb.clone(), vec![Motor::default(); n]);
        rows.push(("motor_motor", "aos", $scalar, $base + 5, Box::new(move || {
            mark!(begin, $base + 5);
            for ((o, x), y) in mo4.iter_mut().zip(&a4).zip(&b4) { *o = gp_motor_motor(*x, *y); }
            mark!(end, $base + 5);
            black_box(&mo4);
            (mo4[n / 2].s + mo4[n - 1].e0123) as f64
        })));
        let a5 = ma.clone();
        rows.push(("motor_motor_chain", "scalar", $scalar, $base + 6, Box::new(move || {
            mark!(begin, $base + 6);
            let mut m = m0;
            for x in &a5 { m = gp_motor_motor(m, *x); }
            mark!(end, $base + 6);
            black_box(m);
            (m.s + m.e0123) as f64
        })));
        for name in ["lines_batch", "lines_single"] {
            let (l6, mut lo6) = (lines.clone(), vec![Line::default(); n]);
            rows.push((name, if name == "lines_batch" { "aos-loop" } else { "aos" }, $scalar, $base + 7,
                       Box::new(move || {
                mark!(begin, $base + 7);
                for (o, l) in lo6.iter_mut().zip(&l6) { *o = motor_on_line(m0, *l); }
                mark!(end, $base + 7);
                black_box(&lo6);
                (lo6[n / 2].e01 + lo6[n - 1].e12) as f64
            })));
        }
        // pgagen's <k>_simd: the linear form, its setup hoisted out of the loop
        for name in ["lines_batch", "lines_single"] {
            let (l6, mut lo6) = (lines.clone(), vec![Line::default(); n]);
            rows.push((name, if name == "lines_batch" { "simd-loop" } else { "simd" }, $scalar, $base + 8,
                       Box::new(move || {
                mark!(begin, $base + 8);
                for (o, l) in lo6.iter_mut().zip(&l6) { *o = motor_on_line_simd(m0, *l); }
                mark!(end, $base + 8);
                black_box(&lo6);
                (lo6[n / 2].e01 + lo6[n - 1].e12) as f64
            })));
        }
        let (p2s, mut po2s) = (pts.clone(), vec![Point::default(); n]);
        rows.push(("points_single", "simd", $scalar, $base + 9, Box::new(move || {
            mark!(begin, $base + 9);
            for (o, p) in po2s.iter_mut().zip(&p2s) { *o = motor_on_unit_point_simd(m0, *p); }
            mark!(end, $base + 9);
            black_box(&po2s);
            (po2s[n / 2].e032 + po2s[n - 1].e021) as f64
        })));
        let (q7s, mut qo7s) = (planes.clone(), vec![Plane::default(); n]);
        rows.push(("planes_batch", "simd-loop", $scalar, $base + 10, Box::new(move || {
            mark!(begin, $base + 10);
            for (o, q) in qo7s.iter_mut().zip(&q7s) { *o = motor_on_plane_simd(m0, *q); }
            mark!(end, $base + 10);
            black_box(&qo7s);
            (qo7s[n / 2].e0 + qo7s[n - 1].e3) as f64
        })));
        // structure of arrays: pgagen's <k>_soa / <k>_batch_soa
        let fld = |v: &Vec<Motor>, f: fn(&Motor) -> $t| -> Vec<$t> { v.iter().map(f).collect() };
        let mfields = |v: &Vec<Motor>| -> Vec<Vec<$t>> {
            vec![fld(v, |m| m.s), fld(v, |m| m.e23), fld(v, |m| m.e31), fld(v, |m| m.e12),
                 fld(v, |m| m.e01), fld(v, |m| m.e02), fld(v, |m| m.e03), fld(v, |m| m.e0123)]
        };
        let (x8, y8, z8) = (pts.iter().map(|p| p.e032).collect::<Vec<$t>>(),
                            pts.iter().map(|p| p.e013).collect::<Vec<$t>>(),
                            pts.iter().map(|p| p.e021).collect::<Vec<$t>>());
        let (mut a8, mut b8, mut c8) = (vec![0.0 as $t; n], vec![0.0 as $t; n], vec![0.0 as $t; n]);
        rows.push(("points_batch", "soa", $scalar, $base + 11, Box::new(move || {
            mark!(begin, $base + 11);
            motor_on_unit_point_batch_soa(m0, &x8, &y8, &z8, &mut a8, &mut b8, &mut c8);
            mark!(end, $base + 11);
            black_box(&a8);
            (a8[n / 2] + c8[n - 1]) as f64
        })));
        let m9 = mfields(&ms);
        let (x9, y9, z9) = (pts.iter().map(|p| p.e032).collect::<Vec<$t>>(),
                            pts.iter().map(|p| p.e013).collect::<Vec<$t>>(),
                            pts.iter().map(|p| p.e021).collect::<Vec<$t>>());
        let (mut a9, mut b9, mut c9) = (vec![0.0 as $t; n], vec![0.0 as $t; n], vec![0.0 as $t; n]);
        rows.push(("motor_per_point", "soa", $scalar, $base + 12, Box::new(move || {
            mark!(begin, $base + 12);
            let m = &m9;
            motor_on_unit_point_soa(&m[0], &m[1], &m[2], &m[3], &m[4], &m[5], &m[6], &m[7],
                                    &x9, &y9, &z9, &mut a9, &mut b9, &mut c9);
            mark!(end, $base + 12);
            black_box(&a9);
            (a9[n / 2] + c9[n - 1]) as f64
        })));
        let (fa, fb) = (mfields(&ma), mfields(&mb));
        let mut fo: Vec<Vec<$t>> = (0..8).map(|_| vec![0.0 as $t; n]).collect();
        rows.push(("motor_motor", "soa", $scalar, $base + 13, Box::new(move || {
            mark!(begin, $base + 13);
            let (a, b) = (&fa, &fb);
            if let [o0, o1, o2, o3, o4, o5, o6, o7] = &mut fo[..] {
                gp_motor_motor_soa(&a[0], &a[1], &a[2], &a[3], &a[4], &a[5], &a[6], &a[7],
                                   &b[0], &b[1], &b[2], &b[3], &b[4], &b[5], &b[6], &b[7],
                                   o0, o1, o2, o3, o4, o5, o6, o7);
            }
            mark!(end, $base + 13);
            black_box(&fo);
            (fo[0][n / 2] + fo[7][n - 1]) as f64
        })));
        let lf: Vec<Vec<$t>> = vec![lines.iter().map(|l| l.e23).collect(), lines.iter().map(|l| l.e31).collect(),
                                    lines.iter().map(|l| l.e12).collect(), lines.iter().map(|l| l.e01).collect(),
                                    lines.iter().map(|l| l.e02).collect(), lines.iter().map(|l| l.e03).collect()];
        let mut lo: Vec<Vec<$t>> = (0..6).map(|_| vec![0.0 as $t; n]).collect();
        rows.push(("lines_batch", "soa", $scalar, $base + 14, Box::new(move || {
            mark!(begin, $base + 14);
            let l = &lf;
            if let [o0, o1, o2, o3, o4, o5] = &mut lo[..] {
                motor_on_line_batch_soa(m0, &l[0], &l[1], &l[2], &l[3], &l[4], &l[5],
                                        o0, o1, o2, o3, o4, o5);
            }
            mark!(end, $base + 14);
            black_box(&lo);
            (lo[3][n / 2] + lo[2][n - 1]) as f64
        })));
        let qf: Vec<Vec<$t>> = vec![planes.iter().map(|q| q.e0).collect(), planes.iter().map(|q| q.e1).collect(),
                                    planes.iter().map(|q| q.e2).collect(), planes.iter().map(|q| q.e3).collect()];
        let mut qo: Vec<Vec<$t>> = (0..4).map(|_| vec![0.0 as $t; n]).collect();
        rows.push(("planes_batch", "soa", $scalar, $base + 15, Box::new(move || {
            mark!(begin, $base + 15);
            let q = &qf;
            if let [o0, o1, o2, o3] = &mut qo[..] {
                motor_on_plane_batch_soa(m0, &q[0], &q[1], &q[2], &q[3], o0, o1, o2, o3);
            }
            mark!(end, $base + 15);
            black_box(&qo);
            (qo[0][n / 2] + qo[3][n - 1]) as f64
        })));
        let (q7, mut qo7) = (planes.clone(), vec![Plane::default(); n]);
        rows.push(("planes_batch", "aos-loop", $scalar, $base + 16, Box::new(move || {
            mark!(begin, $base + 16);
            for (o, q) in qo7.iter_mut().zip(&q7) { *o = motor_on_plane(m0, *q); }
            mark!(end, $base + 16);
            black_box(&qo7);
            (qo7[n / 2].e0 + qo7[n - 1].e3) as f64
        })));
    }};
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if args.len() != 3 {
        eprintln!("usage: bench N REPS");
        std::process::exit(2);
    }
    let n: usize = args[1].parse().expect("N");
    let reps: usize = args[2].parse().expect("REPS");
    let inner = if n >= 1 << 20 { 1 } else { ((1 << 20) + n - 1) / n };
    let mut rows: Vec<Row> = Vec::new();
    rows!(pga3df, f32, "float", 0x7000, n, &mut rows);
    rows!(pga3dd, f64, "double", 0x7100, n, &mut rows);
    let mut ns = vec![vec![0.0f64; reps]; rows.len()];
    let mut sink = 0.0f64;
    for r in 0..=reps {
        for (k, row) in rows.iter_mut().enumerate() {
            let t0 = Instant::now();
            for _ in 0..inner { sink += (row.4)(); }
            let t = t0.elapsed().as_nanos() as f64 / (inner * n) as f64;
            if r > 0 { ns[k][r - 1] = t; }
        }
    }
    for (k, row) in rows.iter_mut().enumerate() {
        let check = (row.4)();
        let list: Vec<String> = ns[k].iter().map(|t| format!("{:.6}", t)).collect();
        println!("{{\"row\": \"{}\", \"form\": \"{}\", \"scalar\": \"{}\", \"n\": {}, \"mark\": {}, \"check\": {:e}, \"ns\": [{}]}}",
                 row.0, row.1, row.2, n, row.3, check, list.join(", "));
    }
    black_box(sink);
}
