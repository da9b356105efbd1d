// pgagen playground: live results of /v1/gen as you type (debounced), a conventions view,
// shareable URLs (?expr=&dim=&in=NAME:KIND&assume=NAME:WHAT&profile=&lang=&batch=).
// No external scripts; highlighting comes from the server (Pygments).
"use strict";
// el() comes from dom.js.

const $ = (id) => document.getElementById(id);
const DEBOUNCE_MS = 120;
const VERIFY_DELAY_MS = 400;
const LANG_LABEL = { c: "C", cpp: "C++", rust: "Rust", glsl: "GLSL", python: "Python",
                     cuda: "CUDA", wgsl: "WGSL" };
const GUESS = { M: "motor", V: "motor", R: "rotor", T: "translator", P: "point", Q: "point",
                X: "point", L: "line", D: "direction", B: "bivector", F: "flector",
                E: "plane", p: "plane", s: "scalar", a: "plane", b: "plane" };
const state = { options: null, inputs: new Map(), batchNames: [], seq: 0, timer: null, abort: null,
                lastKey: "", times: { input: 0, sent: 0, received: 0, render: 0, seq: 0 } };
window.pgagenTimes = state.times;          // read by bench/bench_serve.py

function opsText(ops) {
  const keys = Object.keys(ops).filter((k) => ops[k] || k === "mul" || k === "add");
  return keys.map((k) => `${ops[k]} ${k}`).join(", ");
}

async function api(path, body, signal) {
  const init = body === undefined ? { signal } : {
    method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify(body), signal };
  const r = await fetch(path, init);
  let data = null;
  try { data = await r.json(); } catch (e) { data = { error: { message: `HTTP ${r.status}` } }; }
  return { ok: r.ok, status: r.status, data };
}

// -- the form <-> the URL -------------------------------------------------------------------

function kindsOf(dim) { return state.options.kinds[String(dim)] || ["multivector"]; }

function namesIn(expr) {
  const names = [];
  const re = /[A-Za-z_][A-Za-z0-9_]*/g;
  let m;
  while ((m = re.exec(expr)) !== null) {
    const rest = expr.slice(m.index + m[0].length);
    if (/^\s*\(/.test(rest)) continue;               // a function call
    if (m.index > 0 && /[0-9.]/.test(expr[m.index - 1])) continue;   // 1e3
    if (!names.includes(m[0])) names.push(m[0]);
  }
  return names;
}

function syncInputs() {
  const names = namesIn($("expr").value);
  const rows = $("input-rows");
  const kinds = kindsOf($("dim").value);
  rows.textContent = "";
  for (const n of names) {
    if (!state.inputs.has(n)) {
      const g = GUESS[n] || GUESS[n[0]] || "multivector";
      state.inputs.set(n, { kind: kinds.includes(g) ? g : "multivector", assume: "" });
    }
    const cur = state.inputs.get(n);
    if (!kinds.includes(cur.kind)) cur.kind = "multivector";
    const kind = el("select", { class: "kind", "data-name": n, "aria-label": `kind of ${n}` });
    for (const k of kinds) kind.append(el("option", { value: k, text: k }));
    kind.value = cur.kind;
    const assume = el("select", { class: "assume", "data-name": n,
                                  "aria-label": `assumption on ${n}` });
    for (const [v, t] of [["", "no assumption"], ["normalized", "normalized"], ["unit", "unit"]])
      assume.append(el("option", { value: v, text: t }));
    assume.value = cur.assume;
    kind.addEventListener("change", () => { cur.kind = kind.value; changed(); });
    assume.addEventListener("change", () => { cur.assume = assume.value; changed(); });
    rows.append(el("div", { class: "input-row", "data-name": n }, el("code", { text: n }),
                   kind, assume));
  }
  if (!names.length) rows.append(el("span", { class: "muted", text: "no inputs" }));
  return names;
}

function request() {
  const names = namesIn($("expr").value);
  const langs = [...document.querySelectorAll("#lang-boxes input:checked")].map((x) => x.value);
  return {
    expr: $("expr").value.trim(), dim: Number($("dim").value), profile: $("profile").value,
    inputs: names.map((n) => `${n}:${state.inputs.get(n).kind}`),
    assumptions: names.filter((n) => state.inputs.get(n).assume)
                      .map((n) => `${n}:${state.inputs.get(n).assume}`),
    langs, scalar: $("scalar").value,
    batch: !$("batch").checked ? null : (state.batchNames.length ? state.batchNames : true),
  };
}

function shareURL(req) {
  const q = new URLSearchParams();
  q.set("expr", req.expr);
  q.set("dim", req.dim);
  for (const x of req.inputs) q.append("in", x);
  for (const x of req.assumptions) q.append("assume", x);
  if (req.profile !== state.options.default_profile) q.set("profile", req.profile);
  if (req.langs.join(",") !== state.options.langs.join(",")) q.set("lang", req.langs.join(","));
  if (req.scalar !== "double") q.set("scalar", req.scalar);
  if (req.batch) q.set("batch", req.batch === true ? "1" : req.batch.join(","));
  return `/?${q.toString().replace(/\+/g, "%20")}`;
}

function fromURL() {
  const q = new URLSearchParams(location.search);
  if (q.get("view") === "conventions") showView("conventions");
  $("expr").value = q.has("expr") ? q.get("expr") : "M >> P";
  const dim = q.get("dim") || "3";
  if (state.options.dims.map(String).includes(dim)) $("dim").value = dim;
  if (q.get("profile") && state.options.profiles.includes(q.get("profile")))
    $("profile").value = q.get("profile");
  if (q.get("scalar") === "float") $("scalar").value = "float";
  const batch = (q.get("batch") || "").trim();     // 1 / true, or the per-element inputs
  $("batch").checked = batch !== "" && !["0", "false", "no"].includes(batch.toLowerCase());
  state.batchNames = ["1", "true", "yes"].includes(batch.toLowerCase()) ? []
    : batch.split(",").map((x) => x.trim()).filter((x) => /^[A-Za-z_]\w*$/.test(x));
  const langs = q.getAll("lang").flatMap((x) => x.split(",")).filter(Boolean);
  for (const box of document.querySelectorAll("#lang-boxes input"))
    box.checked = !langs.length || langs.includes(box.value);
  const given = q.has("expr") || q.has("in");
  const ins = given ? q.getAll("in") : ["M:motor", "P:point"];
  const ass = given ? q.getAll("assume") : ["M:normalized", "P:unit"];
  for (const s of ins) {
    const [n, k] = s.split(":");
    if (n && k) state.inputs.set(n, { kind: k, assume: "" });
  }
  for (const s of ass) {
    const [n, w] = s.split(":");
    if (state.inputs.has(n)) state.inputs.get(n).assume = w;
  }
}

// -- live results ---------------------------------------------------------------------------

function changed() {
  state.times.input = performance.now();
  syncInputs();
  clearTimeout(state.timer);
  state.timer = setTimeout(update, DEBOUNCE_MS);
}

function showError(err) {
  const box = $("expr-error");
  box.textContent = "";
  if (err.column) box.append(" ".repeat(err.column - 1) + "^\n");
  box.append(el("span", { class: "msg", text: err.message }));
  box.hidden = false;
  $("expr").setAttribute("aria-invalid", "true");
}

function clearError() {
  $("expr-error").hidden = true;
  $("expr").removeAttribute("aria-invalid");
}

async function update() {
  const req = request();
  const key = JSON.stringify(req);
  history.replaceState(null, "", shareURL(req));
  if (key === state.lastKey) return;
  state.lastKey = key;
  if (!req.expr) { document.body.dataset.state = "idle"; return; }
  const seq = ++state.seq;
  if (state.abort) state.abort.abort();
  state.abort = new AbortController();
  document.body.dataset.state = "loading";
  $("status").textContent = "deriving…";
  $("status").className = "muted";
  let res;
  state.times.sent = performance.now();
  try {
    res = await api("/v1/gen", { ...req, highlight: true }, state.abort.signal);
    state.times.received = performance.now();
  } catch (e) {
    if (e.name === "AbortError") return;
    res = { ok: false, status: 0, data: { error: { message: String(e) } } };
  }
  if (seq !== state.seq) return;
  if (!res.ok) {
    const err = res.data.error || { message: `HTTP ${res.status}` };
    showError(err);
    $("status").textContent = `error (HTTP ${res.status})`;
    $("status").className = "bad";
    document.body.dataset.state = "error";
    state.times.render = performance.now(); state.times.seq = seq;
    return;
  }
  clearError();
  render(res.data, req);
  state.times.render = performance.now(); state.times.seq = seq;
  document.body.dataset.state = "ok";
  verify(req, seq);
}

function render(d, req) {
  const out = d.output.kind || "custom";
  $("status").textContent = `${req.expr} in R(${req.dim},0,1): output ${out} ` +
                            `(${d.output.blades.join(", ")})`;
  const c = d.counts;
  const counts = $("counts");
  counts.textContent = "";
  const head = el("p", { class: "headline" }, "optimized: ", el("b", { text: opsText(c.optimized) }),
                  el("span", { class: "muted", text: `  (naive ${opsText(c.naive)})` }));
  if (c.per_element) head.append(el("span", { class: "muted",
                                              text: `; per element ${opsText(c.per_element)}` }));
  const keys = [...new Set(Object.values(c).flatMap((o) => Object.keys(o)))];
  const table = el("table", { class: "ops", id: "ops-table" });
  table.append(el("tr", {}, el("th", { text: "" }), ...keys.map((k) => el("th", { text: k }))));
  for (const [label, ops] of Object.entries(c))
    table.append(el("tr", { "data-row": label }, el("td", { text: label }),
                    ...keys.map((k) => el("td", { text: String(ops[k] || 0) }))));
  counts.append(head, table);
  $("program").textContent = d.program.join("\n");
  const grid = $("code");
  grid.textContent = "";
  const order = ["c", "cpp", "rust", "glsl", "python", "cuda", "wgsl"];
  const langs = Object.keys(d.primary).sort((a, b) => order.indexOf(a) - order.indexOf(b));
  for (const lang of langs) {
    const file = d.primary[lang];
    const text = d.files[file];
    const code = highlighted(d.highlighted[file], text);
    const copy = el("button", { type: "button", class: "copy", text: "Copy" });
    copy.addEventListener("click", () => copyText(text, copy));
    const dl = el("button", { type: "button", class: "download", text: "Download" });
    dl.addEventListener("click", () => download(file, text));
    grid.append(el("article", { class: "panel", "data-lang": lang },
                   el("header", {}, el("h3", {}, LANG_LABEL[lang] || lang, el("small", { text: file })),
                      copy, dl),
                   el("pre", { class: "hl" }, code)));
  }
  const zip = el("button", { type: "button", id: "download-zip",
                              text: "Download the library (.zip)" });
  zip.addEventListener("click", () => downloadZip(req, zip));
  grid.append(el("div", { class: "row" }, zip,
                 el("span", { class: "muted", text: "what `pgagen build` writes for this kernel" })));
  $("verify").textContent = "";
  $("verify").append(el("div", { class: "box muted", text: "verifying against the reference…" }));
}

// The server's Pygments HTML, rebuilt as DOM nodes: only <span class> elements and text
// are kept (parsed in an inert document: nothing in it runs or loads), so no string the
// server returns is ever inserted as HTML; without it, the plain text.
function highlighted(html, plain) {
  const code = el("code");
  if (typeof html !== "string") { code.textContent = plain; return code; }
  // (the parser drops one newline right after <pre>: the one written here)
  const doc = new DOMParser().parseFromString(`<pre>\n${html}</pre>`, "text/html");
  const copy = (from, to) => {
    for (const n of from.childNodes) {
      if (n.nodeType === Node.ELEMENT_NODE && n.tagName === "SPAN") {
        const cls = (n.getAttribute("class") || "").replace(/[^A-Za-z0-9_ -]/g, "");
        const span = el("span", cls ? { class: cls } : {});
        copy(n, span);
        to.append(span);
      } else {
        to.append(n.textContent);
      }
    }
  };
  copy(doc.body.firstChild || doc.body, code);
  return code;
}

async function downloadZip(req, button) {
  // the request as a one-kernel spec (its tables as JSON), built by /v1/build
  const kernel = { name: "kernel", expr: req.expr, in: req.inputs, assume: req.assumptions };
  if (req.batch) kernel.batch = req.batch;
  const spec = { library: { name: `pga${req.dim}d`, dim: req.dim, profile: req.profile,
                            scalar: req.scalar, langs: req.langs }, kernel: [kernel] };
  button.disabled = true;
  try {
    const r = await fetch("/v1/build", { method: "POST", headers: { "Content-Type": "application/json" },
                                         body: JSON.stringify({ spec, filename: "playground.toml" }) });
    if (!r.ok) { button.textContent = `build failed (HTTP ${r.status})`; return; }
    const a = el("a", { href: URL.createObjectURL(await r.blob()), download: `pga${req.dim}d.zip` });
    document.body.append(a); a.click(); a.remove();
  } finally { button.disabled = false; }
}

async function verify(req, seq) {
  await new Promise((ok) => setTimeout(ok, VERIFY_DELAY_MS));
  // typing went on (a newer request, or input not yet sent): verify the newer one
  if (seq !== state.seq || state.times.input > state.times.render) return;
  let res;
  try { res = await api("/v1/gen", { ...req, verify: true }); } catch (e) { return; }
  if (seq !== state.seq) return;
  const box = $("verify");
  box.textContent = "";
  if (!res.ok) {
    box.append(el("div", { class: "box verify-bad",
                           text: `verification not run: ${res.data.error.message}` }));
    return;
  }
  const v = res.data.verify;
  const div = el("div", { class: "box", id: "verify-result" },
                 el("span", { class: v.ok ? "verify-ok" : "verify-bad",
                              text: v.ok ? "verified ✓ " : "verification FAILED " }),
                 el("span", { text: `${v.passed} passed, ${v.failed} failed` }));
  const details = el("details", {}, el("summary", { text: "report" }),
                     el("pre", { text: v.text }));
  div.append(details);
  box.append(div);
}

async function copyText(text, button) {
  try { await navigator.clipboard.writeText(text); }
  catch (e) {
    const t = el("textarea");
    t.value = text; document.body.append(t); t.select(); document.execCommand("copy"); t.remove();
  }
  const label = button.dataset.label || (button.dataset.label = button.textContent);
  button.textContent = "Copied";
  setTimeout(() => { button.textContent = label; }, 1200);
}

function download(name, text) {
  const a = el("a", { href: URL.createObjectURL(new Blob([text], { type: "text/plain" })),
                      download: name });
  document.body.append(a); a.click(); a.remove();
}

// -- conventions view -----------------------------------------------------------------------

function showView(which) {
  const conv = which === "conventions";
  $("kernel-view").hidden = conv;
  $("conventions-view").hidden = !conv;
  $("tab-kernel").setAttribute("aria-pressed", String(!conv));
  $("tab-conventions").setAttribute("aria-pressed", String(conv));
  if (conv) compare();
}

async function compare() {
  const from = $("cv-from").value, to = $("cv-to").value, dim = $("cv-dim").value;
  $("cv-status").textContent = "comparing…";
  $("cv-report").textContent = "";
  const q = new URLSearchParams({ from, to, dims: dim });
  const res = await api(`/v1/conventions/compare?${q}`);
  const box = $("cv-compare");
  box.textContent = "";
  if (!res.ok) { $("cv-status").textContent = res.data.error.message; return; }
  const c = res.data[0];
  $("cv-status").textContent = `${c.to} relative to ${c.from} in R(${c.dim},0,1); ${c.grades}`;
  const part = el("div", { class: "box", id: "cv-signs" }, el("h3", { text: "Sign differences" }));
  for (const [op, t] of Object.entries(c.tables)) {
    const entries = Object.entries(t);
    part.append(el("p", {}, el("b", { text: `${op}: ` }),
                   entries.length ? `${entries.length} case(s) differ` : "same signs"));
    if (entries.length) {
      const table = el("table", { class: "signs" });
      table.append(el("tr", {}, el("th", { text: op === "dual" ? "grade" : "operands" }),
                      el("th", { text: "relation" })));
      for (const [k, v] of entries) table.append(el("tr", {}, el("td", { text: k }),
                                                    el("td", { text: v })));
      part.append(table);
    }
  }
  const map = el("div", { class: "box" }, el("h3", { text: `Coefficient map (${c.to} blade = ± ${c.from} blade)` }));
  const table = el("table", { class: "signs" });
  for (const [kind, rows] of Object.entries(c.kinds))
    table.append(el("tr", {}, el("th", { text: kind }),
                    el("td", { text: rows.map(([a, b]) => `${a} → ${b}`).join(",  ") })));
  map.append(table);
  box.append(part, map);
}

async function runChecks() {
  const to = $("cv-to").value, dim = $("cv-dim").value;
  $("cv-report").textContent = "running identity checks…";
  const q = new URLSearchParams({ dims: dim, profile: to });
  const res = await api(`/v1/conventions?${q}`);
  const box = $("cv-report");
  box.textContent = "";
  if (!res.ok) { box.textContent = res.data.error.message; return; }
  const r = res.data.results[0];
  const table = el("table", { class: "signs" });
  for (const [name, c] of Object.entries(r.checks))
    table.append(el("tr", {}, el("th", { text: name }),
                    el("td", { class: c.status, text: c.status }), el("td", { text: c.summary })));
  box.append(el("div", { class: "box" }, el("h3", { text: `Identity checks: ${r.profile}, d = ${r.dim}` }),
                table));
}

// -- start ----------------------------------------------------------------------------------

async function start() {
  const res = await api("/v1/options");
  state.options = res.data;
  const o = state.options;
  $("version").textContent = `pgagen ${o.version}`;
  for (const d of o.dims) {
    $("dim").append(el("option", { value: d, text: `${d}D` }));
    $("cv-dim").append(el("option", { value: d, text: `${d}D` }));
  }
  for (const p of o.profiles) {
    $("profile").append(el("option", { value: p, text: p }));
    $("cv-to").append(el("option", { value: p, text: p }));
    $("cv-from").append(el("option", { value: p, text: p }));
  }
  $("profile").value = o.default_profile;
  $("cv-from").value = o.default_profile;
  $("cv-to").value = o.profiles.find((p) => p !== o.default_profile) || o.default_profile;
  $("cv-dim").value = "3";
  for (const l of o.langs) {
    const box = el("input", { type: "checkbox", value: l, id: `lang-${l}` });
    box.checked = true;
    box.addEventListener("change", changed);
    $("lang-boxes").append(el("label", { class: "check" }, box, ` ${LANG_LABEL[l] || l}`));
  }
  // no inline handlers in the page (a Content-Security-Policy without 'unsafe-inline')
  for (const f of document.querySelectorAll("form"))
    f.addEventListener("submit", (e) => e.preventDefault());
  fromURL();
  for (const id of ["expr"]) $(id).addEventListener("input", changed);
  for (const id of ["dim", "profile", "scalar", "batch"]) $(id).addEventListener("change", changed);
  $("share").addEventListener("click", () => {
    copyText(location.href, $("share"));
    $("share-note").textContent = "link copied";
  });
  $("tab-kernel").addEventListener("click", () => showView("kernel"));
  $("tab-conventions").addEventListener("click", () => showView("conventions"));
  for (const id of ["cv-from", "cv-to", "cv-dim"]) $(id).addEventListener("change", compare);
  $("cv-checks").addEventListener("click", runChecks);
  syncInputs();
  update();
}

start();
