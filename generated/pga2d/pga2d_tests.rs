//! pga2d: every kernel on up to 2 input(s) drawn at generation time, checked
//! against the values the reference evaluator (pgagen.reference) gave for them.  Written by
//! pgagen (packages "rust"); run with `cargo test --offline`.
//! A value passes when |got - want| <= 1e-09 + 1e-09 * max(1, max |want|).

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

use pga2d as lib;

fn check(kernel: &str, field: &str, got: f64, want: f64, scale: f64) {
    let tol = 1e-09 + 1e-09 * scale;
    let err = (got - want).abs();
    assert!(
        err <= tol,
        "{kernel}.{field}: got {got}, want {want} (|err| {err:e} > {tol:e})"
    );
}

#[test]
fn point_from_coords_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -0.4435844416744875;
        let r = lib::point_from_coords(a0, a1);
        check("point_from_coords", "e01", r.e01, -0.4435844416745, 1.0);
        check("point_from_coords", "e20", r.e20, 0.0, 1.0);
        check("point_from_coords", "e12", r.e12, 1.0, 1.0);
    }
    {
        let a0: f64 = -2.7149542131173803;
        let a1: f64 = 0.0;
        let r = lib::point_from_coords(a0, a1);
        check("point_from_coords", "e01", r.e01, 0.0, 2.714954213117);
        check(
            "point_from_coords",
            "e20",
            r.e20,
            -2.714954213117,
            2.714954213117,
        );
        check("point_from_coords", "e12", r.e12, 1.0, 2.714954213117);
    }
}

#[test]
fn direction_from_coords_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -0.4941041465525846;
        let r = lib::direction_from_coords(a0, a1);
        check("direction_from_coords", "e01", r.e01, -0.4941041465526, 1.0);
        check("direction_from_coords", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0: f64 = 0.7247487119635323;
        let a1: f64 = 0.0;
        let r = lib::direction_from_coords(a0, a1);
        check("direction_from_coords", "e01", r.e01, 0.0, 1.0);
        check("direction_from_coords", "e20", r.e20, 0.7247487119635, 1.0);
    }
}

#[test]
fn line_from_normal_distance_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -1.0446246597275468;
        let a2: f64 = 0.2588770075611762;
        let r = lib::line_from_normal_distance(a0, a1, a2);
        check(
            "line_from_normal_distance",
            "e0",
            r.e0,
            -0.2588770075612,
            1.044624659728,
        );
        check("line_from_normal_distance", "e1", r.e1, 0.0, 1.044624659728);
        check(
            "line_from_normal_distance",
            "e2",
            r.e2,
            -1.044624659728,
            1.044624659728,
        );
    }
    {
        let a0: f64 = -0.002486783755847549;
        let a1: f64 = 0.0;
        let a2: f64 = 0.02648419431749902;
        let r = lib::line_from_normal_distance(a0, a1, a2);
        check(
            "line_from_normal_distance",
            "e0",
            r.e0,
            -0.0264841943175,
            1.0,
        );
        check(
            "line_from_normal_distance",
            "e1",
            r.e1,
            -0.002486783755848,
            1.0,
        );
        check("line_from_normal_distance", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn rotor_from_point_angle_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 2.575311293434086,
            e20: 0.8584183971506698,
            e12: 1.0,
        };
        let a1: f64 = 0.0;
        let r = lib::rotor_from_point_angle(a0, a1);
        check("rotor_from_point_angle", "s", r.s, 1.0, 1.0);
        check("rotor_from_point_angle", "e01", r.e01, 0.0, 1.0);
        check("rotor_from_point_angle", "e20", r.e20, 0.0, 1.0);
        check("rotor_from_point_angle", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 1860.4195126851441,
            e20: 69.244250787154,
            e12: 1.0,
        };
        let a1: f64 = 1.4772279444674932;
        let r = lib::rotor_from_point_angle(a0, a1);
        check(
            "rotor_from_point_angle",
            "s",
            r.s,
            0.7394024308724,
            1252.552973686,
        );
        check(
            "rotor_from_point_angle",
            "e01",
            r.e01,
            -1252.552973686,
            1252.552973686,
        );
        check(
            "rotor_from_point_angle",
            "e20",
            r.e20,
            -46.61964231334,
            1252.552973686,
        );
        check(
            "rotor_from_point_angle",
            "e12",
            r.e12,
            -0.6732637263509,
            1252.552973686,
        );
    }
}

#[test]
fn translator_from_vector_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -1.151157103749474;
        let r = lib::translator_from_vector(a0, a1);
        check("translator_from_vector", "s", r.s, 1.0, 1.0);
        check("translator_from_vector", "e01", r.e01, 0.0, 1.0);
        check(
            "translator_from_vector",
            "e20",
            r.e20,
            -0.5755785518747,
            1.0,
        );
    }
    {
        let a0: f64 = 1.325698871647581;
        let a1: f64 = 0.0;
        let r = lib::translator_from_vector(a0, a1);
        check("translator_from_vector", "s", r.s, 1.0, 1.0);
        check(
            "translator_from_vector",
            "e01",
            r.e01,
            -0.6628494358238,
            1.0,
        );
        check("translator_from_vector", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn motor_on_unit_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.5556549501158087,
            e20: -0.7947513401451513,
            e12: 1.0,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check("motor_on_unit_point", "e01", r.e01, -0.5556549501158, 1.0);
        check("motor_on_unit_point", "e20", r.e20, -0.7947513401452, 1.0);
        check("motor_on_unit_point", "e12", r.e12, 1.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: -0.29875755383797065,
            e20: -0.17538969810912924,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.19166212087288995,
            e20: -0.49649736079534396,
            e12: 1.0,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check("motor_on_unit_point", "e01", r.e01, -0.5424415170911, 1.0);
        check("motor_on_unit_point", "e20", r.e20, 0.1010177468806, 1.0);
        check("motor_on_unit_point", "e12", r.e12, 1.0, 1.0);
    }
}

#[test]
fn join_unit_points_matches_reference() {
    {
        let a0 = lib::Point {
            e01: -1144.9348784281483,
            e20: 418.2677889810641,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: 904.6332753723224,
            e20: -699.5236799642466,
            e12: 1.0,
        };
        let r = lib::join_unit_points(a0, a1);
        check(
            "join_unit_points",
            "e0",
            r.e0,
            -422530.0995488,
            422530.0995488,
        );
        check(
            "join_unit_points",
            "e1",
            r.e1,
            -2049.5681538,
            422530.0995488,
        );
        check(
            "join_unit_points",
            "e2",
            r.e2,
            -1117.791468945,
            422530.0995488,
        );
    }
    {
        let a0 = lib::Point {
            e01: 0.0012774195751129676,
            e20: -0.00018728029597433473,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: -0.001227896460527043,
            e20: 0.0005279227093272097,
            e12: 1.0,
        };
        let r = lib::join_unit_points(a0, a1);
        check("join_unit_points", "e0", r.e0, -4.444179904879e-07, 1.0);
        check("join_unit_points", "e1", r.e1, 0.00250531603564, 1.0);
        check("join_unit_points", "e2", r.e2, 0.0007152030053015, 1.0);
    }
}

#[test]
fn gp_multivector_multivector_matches_reference() {
    {
        let a0 = lib::Multivector {
            s: 0.0,
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
            e012: 0.0,
        };
        let a1 = lib::Multivector {
            s: 1.100425081512727,
            e0: -0.6511927537135148,
            e1: -0.36453305347628145,
            e2: -1.362105997644164,
            e01: -1.378817883883951,
            e20: 1.405222713586849,
            e12: -0.8237795065667394,
            e012: -0.3554812727914011,
        };
        let r = lib::gp_multivector_multivector(a0, a1);
        check("gp_multivector_multivector", "s", r.s, 0.0, 1.0);
        check("gp_multivector_multivector", "e0", r.e0, 0.0, 1.0);
        check("gp_multivector_multivector", "e1", r.e1, 0.0, 1.0);
        check("gp_multivector_multivector", "e2", r.e2, 0.0, 1.0);
        check("gp_multivector_multivector", "e01", r.e01, 0.0, 1.0);
        check("gp_multivector_multivector", "e20", r.e20, 0.0, 1.0);
        check("gp_multivector_multivector", "e12", r.e12, 0.0, 1.0);
        check("gp_multivector_multivector", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Multivector {
            s: 0.013219286939783146,
            e0: 0.3048947571817318,
            e1: -0.5688695276817809,
            e2: -0.14787286435121347,
            e01: 1.271154107528134,
            e20: -0.5365513431943837,
            e12: 0.3671035498501592,
            e012: 0.45899279118746417,
        };
        let a1 = lib::Multivector {
            s: 0.0,
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
            e012: 0.0,
        };
        let r = lib::gp_multivector_multivector(a0, a1);
        check("gp_multivector_multivector", "s", r.s, 0.0, 1.0);
        check("gp_multivector_multivector", "e0", r.e0, 0.0, 1.0);
        check("gp_multivector_multivector", "e1", r.e1, 0.0, 1.0);
        check("gp_multivector_multivector", "e2", r.e2, 0.0, 1.0);
        check("gp_multivector_multivector", "e01", r.e01, 0.0, 1.0);
        check("gp_multivector_multivector", "e20", r.e20, 0.0, 1.0);
        check("gp_multivector_multivector", "e12", r.e12, 0.0, 1.0);
        check("gp_multivector_multivector", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn line_from_points_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.06645892057770039,
            e20: 1.054023770205313,
            e12: 1.5630444822027696,
        };
        let r = lib::line_from_points(a0, a1);
        check("line_from_points", "e0", r.e0, 0.0, 1.0);
        check("line_from_points", "e1", r.e1, 0.0, 1.0);
        check("line_from_points", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.7110175660777465,
            e20: 0.4383297523294237,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.289464937850522,
            e20: -0.7723715423986746,
            e12: -0.7351818789852435,
        };
        let r = lib::line_from_points(a0, a1);
        check("line_from_points", "e0", r.e0, -0.6760508287001, 1.0);
        check("line_from_points", "e1", r.e1, 0.5227272302206, 1.0);
        check("line_from_points", "e2", r.e2, 0.3222520909327, 1.0);
    }
}

#[test]
fn meet_lines_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.6011762910515986,
            e1: -0.32901469874765277,
            e2: 1.7819955503940947,
        };
        let r = lib::meet_lines(a0, a1);
        check("meet_lines", "e01", r.e01, 0.0, 1.0);
        check("meet_lines", "e20", r.e20, 0.0, 1.0);
        check("meet_lines", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.9519507032643874,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.3164430009676418,
            e1: -1.1451275167421864,
            e2: 0.9662285507717473,
        };
        let r = lib::meet_lines(a0, a1);
        check("meet_lines", "e01", r.e01, -1.09010494489, 1.09010494489);
        check("meet_lines", "e20", r.e20, -0.9198019484213, 1.09010494489);
        check("meet_lines", "e12", r.e12, 0.0, 1.09010494489);
    }
}

#[test]
fn line_perp_through_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.5094767465542868,
            e20: -0.11032823681738418,
            e12: -1.1599521681820588,
        };
        let r = lib::line_perp_through_point(a0, a1);
        check("line_perp_through_point", "e0", r.e0, 0.0, 1.0);
        check("line_perp_through_point", "e1", r.e1, 0.0, 1.0);
        check("line_perp_through_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.0628660852699681,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.7935348688863062,
            e20: -0.701900404067092,
            e12: -1.3685860070745965,
        };
        let r = lib::line_perp_through_point(a0, a1);
        check("line_perp_through_point", "e0", r.e0, 0.0, 1.0);
        check("line_perp_through_point", "e1", r.e1, 0.0, 1.0);
        check("line_perp_through_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn line_parallel_through_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.3282616695981666,
            e20: -0.09589711171703369,
            e12: -1.397794638537416,
        };
        let r = lib::line_parallel_through_point(a0, a1);
        check("line_parallel_through_point", "e0", r.e0, 0.0, 1.0);
        check("line_parallel_through_point", "e1", r.e1, 0.0, 1.0);
        check("line_parallel_through_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.2078961963202803,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.6962904486883575,
            e20: -0.9872498992012374,
            e12: 1.0244156434893277,
        };
        let r = lib::line_parallel_through_point(a0, a1);
        check("line_parallel_through_point", "e0", r.e0, 0.0, 1.0);
        check("line_parallel_through_point", "e1", r.e1, 0.0, 1.0);
        check("line_parallel_through_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn point_projected_on_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.6993997418221495,
            e1: 0.20528378326315852,
            e2: -0.920790744829708,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::point_projected_on_line(a0, a1);
        check("point_projected_on_line", "e01", r.e01, 0.0, 1.0);
        check("point_projected_on_line", "e20", r.e20, 0.0, 1.0);
        check("point_projected_on_line", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.711061916120784,
            e1: -2.635141020863521,
            e2: -0.9089183030115868,
        };
        let a1 = lib::Point {
            e01: 0.0012552181205260882,
            e20: -0.4374163493381032,
            e12: 0.0,
        };
        let r = lib::point_projected_on_line(a0, a1);
        check(
            "point_projected_on_line",
            "e01",
            r.e01,
            0.1359550335806,
            1.0,
        );
        check(
            "point_projected_on_line",
            "e20",
            r.e20,
            -0.04689389198894,
            1.0,
        );
        check("point_projected_on_line", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn distance_points_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 1682.7209002785553,
            e20: -731.2943679869139,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: 2823.944442534834,
            e20: -741.6991798191539,
            e12: 1.0,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 1141.270972867, 1141.270972867);
    }
    {
        let a0 = lib::Point {
            e01: 0.0001225578159392775,
            e20: -0.0007443777704613282,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: 0.0013644019535198175,
            e20: -0.00036938592108129643,
            e12: 1.0,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 0.001297226175015, 1.0);
    }
}

#[test]
fn exp_bivector_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::exp_bivector(a0);
        check("exp_bivector", "s", r.s, 1.0, 1.0);
        check("exp_bivector", "e01", r.e01, 0.0, 1.0);
        check("exp_bivector", "e20", r.e20, 0.0, 1.0);
        check("exp_bivector", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.11151070727139399,
            e20: -1.4496178789980556,
            e12: 0.0,
        };
        let r = lib::exp_bivector(a0);
        check("exp_bivector", "s", r.s, 1.0, 1.449617878998);
        check(
            "exp_bivector",
            "e01",
            r.e01,
            -0.1115107072714,
            1.449617878998,
        );
        check(
            "exp_bivector",
            "e20",
            r.e20,
            -1.449617878998,
            1.449617878998,
        );
        check("exp_bivector", "e12", r.e12, 0.0, 1.449617878998);
    }
}

#[test]
fn log_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let r = lib::log_motor(a0);
        check("log_motor", "e01", r.e01, 0.0, 1.0);
        check("log_motor", "e20", r.e20, 0.0, 1.0);
        check("log_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.9855752716885857,
            e20: 0.20157898782365158,
            e12: 0.0,
        };
        let r = lib::log_motor(a0);
        check("log_motor", "e01", r.e01, 0.9855752716886, 1.0);
        check("log_motor", "e20", r.e20, 0.2015789878237, 1.0);
        check("log_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn sqrt_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e01", r.e01, 0.0, 1.0);
        check("sqrt_motor", "e20", r.e20, 0.0, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.7391905900731752,
            e20: -1.0522175547679569,
            e12: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e01", r.e01, 0.3695952950366, 1.0);
        check("sqrt_motor", "e20", r.e20, -0.526108777384, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn interpolate_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let a1: f64 = 1.2693646212660232;
        let r = lib::interpolate_motor(a0, a1);
        check("interpolate_motor", "s", r.s, 1.0, 1.0);
        check("interpolate_motor", "e01", r.e01, 0.0, 1.0);
        check("interpolate_motor", "e20", r.e20, 0.0, 1.0);
        check("interpolate_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.07335524933813906,
            e20: -1.3371351415252428,
            e12: 0.0,
        };
        let a1: f64 = -0.6540948654187325;
        let r = lib::interpolate_motor(a0, a1);
        check("interpolate_motor", "s", r.s, 1.0, 1.0);
        check("interpolate_motor", "e01", r.e01, -0.04798129194359, 1.0);
        check("interpolate_motor", "e20", r.e20, 0.8746132304426, 1.0);
        check("interpolate_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn log_of_exp_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 2277.3342982189965,
            e20: -1990.221521133353,
            e12: -630.7675557006455,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e01", r.e01, -2.500458523161, 2.500458523161);
        check("log_of_exp", "e20", r.e20, 2.185215569531, 2.500458523161);
        check("log_of_exp", "e12", r.e12, 0.6925676709029, 2.500458523161);
    }
    {
        let a0 = lib::Point {
            e01: -0.0009970205722897643,
            e20: -0.000565719488879924,
            e12: 0.0019023131389272285,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e01", r.e01, -0.0009970205722898, 1.0);
        check("log_of_exp", "e20", r.e20, -0.0005657194888799, 1.0);
        check("log_of_exp", "e12", r.e12, 0.001902313138927, 1.0);
    }
}

#[test]
fn exp_of_log_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let r = lib::exp_of_log(a0);
        check("exp_of_log", "s", r.s, 1.0, 1.0);
        check("exp_of_log", "e01", r.e01, 0.0, 1.0);
        check("exp_of_log", "e20", r.e20, 0.0, 1.0);
        check("exp_of_log", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 1.4283143385810406,
            e20: -0.05453399426801271,
            e12: 0.0,
        };
        let r = lib::exp_of_log(a0);
        check("exp_of_log", "s", r.s, 1.0, 1.428314338581);
        check("exp_of_log", "e01", r.e01, 1.428314338581, 1.428314338581);
        check(
            "exp_of_log",
            "e20",
            r.e20,
            -0.05453399426801,
            1.428314338581,
        );
        check("exp_of_log", "e12", r.e12, 0.0, 1.428314338581);
    }
}

#[test]
fn sqrt_squared_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let r = lib::sqrt_squared(a0);
        check("sqrt_squared", "s", r.s, 1.0, 1.0);
        check("sqrt_squared", "e01", r.e01, 0.0, 1.0);
        check("sqrt_squared", "e20", r.e20, 0.0, 1.0);
        check("sqrt_squared", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 1.1952860724017682,
            e20: -0.29116413578289496,
            e12: 0.0,
        };
        let r = lib::sqrt_squared(a0);
        check("sqrt_squared", "s", r.s, 1.0, 1.195286072402);
        check("sqrt_squared", "e01", r.e01, 1.195286072402, 1.195286072402);
        check(
            "sqrt_squared",
            "e20",
            r.e20,
            -0.2911641357829,
            1.195286072402,
        );
        check("sqrt_squared", "e12", r.e12, 0.0, 1.195286072402);
    }
}

#[test]
fn gp_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: -1.3166963730147025,
            e1: -0.4643792673297007,
            e2: 0.7687696095120209,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 1.0);
        check("gp_line_line", "e01", r.e01, 0.0, 1.0);
        check("gp_line_line", "e20", r.e20, 0.0, 1.0);
        check("gp_line_line", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.5229899218949433,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.4858048508200823,
            e1: -1.0187459938171233,
            e2: -0.07884849984009604,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 1.0);
        check("gp_line_line", "e01", r.e01, 0.5327938877372, 1.0);
        check("gp_line_line", "e20", r.e20, -0.04123697077291, 1.0);
        check("gp_line_line", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -1.8886594264918362,
            e20: 0.023128843889949836,
            e12: -0.172619790216911,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.0);
        check("gp_line_point", "e1", r.e1, 0.0, 1.0);
        check("gp_line_point", "e2", r.e2, 0.0, 1.0);
        check("gp_line_point", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.9060726333711745,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.5268669754856936,
            e20: 0.17763756572522094,
            e12: -0.7953684135211297,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.0);
        check("gp_line_point", "e1", r.e1, 0.0, 1.0);
        check("gp_line_point", "e2", r.e2, 0.0, 1.0);
        check("gp_line_point", "e012", r.e012, -0.7206615529393, 1.0);
    }
}

#[test]
fn gp_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.4935855280120249,
            e20: 0.31982968657732624,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.5491677642878505,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.3767647031554728,
            e20: 1.942170397153563,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.11952626097891038,
            e12: 1.7413373700016146,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check("gp_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_line_rotor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 2.0556172293140573,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.16064773283816144,
            e12: 2.361103142491087,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check(
            "gp_line_rotor",
            "e0",
            r.e0,
            -0.3302302474724,
            4.853524299892,
        );
        check("gp_line_rotor", "e1", r.e1, 0.0, 4.853524299892);
        check("gp_line_rotor", "e2", r.e2, 0.0, 4.853524299892);
        check(
            "gp_line_rotor",
            "e012",
            r.e012,
            4.853524299892,
            4.853524299892,
        );
    }
}

#[test]
fn gp_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.700319022261015,
            e01: -0.34538441506313217,
            e20: 2.3358917324469397,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "e0", r.e0, 0.0, 1.0);
        check("gp_line_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_line_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_line_translator", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -1.1704941312720674,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.6953223868672846,
            e01: 0.7477781355597062,
            e20: -1.245503808872554,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "e0", r.e0, -0.8138707731702, 1.0);
        check("gp_line_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_line_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_line_translator", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3978363721134657,
            e01: -0.06785733391307074,
            e20: 0.18891077236855155,
            e12: 0.3883793988369698,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_line_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_line_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_line_motor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.6617705366180268,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.3925428254104373,
            e01: 0.2671209305455045,
            e20: -0.44300808152593424,
            e12: -0.21273972819730969,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "e0", r.e0, 0.9215438128354, 1.0);
        check("gp_line_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_line_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_line_motor", "e012", r.e012, 0.1407848840891, 1.0);
    }
}

#[test]
fn gp_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.4491609557107411,
            e1: -1.3807130349311565,
            e2: -0.6093104920725773,
        };
        let r = lib::gp_point_line(a0, a1);
        check("gp_point_line", "e0", r.e0, 0.0, 1.0);
        check("gp_point_line", "e1", r.e1, 0.0, 1.0);
        check("gp_point_line", "e2", r.e2, 0.0, 1.0);
        check("gp_point_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.7376339893946581,
            e20: -0.3441583814862354,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 2.3273289016180874,
            e1: -0.5216979816486141,
            e2: 0.44086461826420753,
        };
        let r = lib::gp_point_line(a0, a1);
        check("gp_point_line", "e0", r.e0, -0.2330949099863, 1.0);
        check("gp_point_line", "e1", r.e1, 0.0, 1.0);
        check("gp_point_line", "e2", r.e2, 0.0, 1.0);
        check("gp_point_line", "e012", r.e012, 0.504743460142, 1.0);
    }
}

#[test]
fn gp_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.023233815137325812,
            e20: -0.7638032892256396,
            e12: 0.5971613951879846,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, 0.0, 1.0);
        check("gp_point_point", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.6092904294091431,
            e20: 1.0707995767718,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.2281372642751566,
            e20: 0.44966769773381265,
            e12: -0.4427522919639453,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, -0.4740989668497, 1.0);
        check("gp_point_point", "e20", r.e20, -0.2697647340926, 1.0);
    }
}

#[test]
fn gp_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.06183296826399306,
            e20: -0.14466109059833826,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 1.4705817594367232,
            e20: -0.7545249058815762,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.8262817083254606,
            e20: -1.0764958865157601,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.6946229729376037,
            e12: -0.4344361278923764,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "s", r.s, 0.0, 1.0);
        check("gp_point_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_point_rotor", "e20", r.e20, 0.0, 1.0);
        check("gp_point_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.22521270848815483,
            e20: -1.0117928902558377,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.3105964550214786,
            e12: 0.15903956938640632,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "s", r.s, 0.0, 1.290234443007);
        check(
            "gp_point_rotor",
            "e01",
            r.e01,
            -0.4560780829449,
            1.290234443007,
        );
        check(
            "gp_point_rotor",
            "e20",
            r.e20,
            -1.290234443007,
            1.290234443007,
        );
        check("gp_point_rotor", "e12", r.e12, 0.0, 1.290234443007);
    }
}

#[test]
fn gp_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.5382434793872366,
            e01: 0.32713077113103495,
            e20: -0.30457759499048437,
        };
        let r = lib::gp_point_translator(a0, a1);
        check("gp_point_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_point_translator", "e20", r.e20, 0.0, 1.0);
        check("gp_point_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -1.0795362145186316,
            e20: 1.6988896828399034,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.8391157162946216,
            e01: -0.8399331144352239,
            e20: -1.8788054574697302,
        };
        let r = lib::gp_point_translator(a0, a1);
        check(
            "gp_point_translator",
            "e01",
            r.e01,
            -0.9058558039118,
            1.425565033122,
        );
        check(
            "gp_point_translator",
            "e20",
            r.e20,
            1.425565033122,
            1.425565033122,
        );
        check("gp_point_translator", "e12", r.e12, 0.0, 1.425565033122);
    }
}

#[test]
fn gp_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.818018303516467,
            e01: 0.3901315739964464,
            e20: -0.16986994934091354,
            e12: 0.3255251611019675,
        };
        let r = lib::gp_point_motor(a0, a1);
        check("gp_point_motor", "s", r.s, 0.0, 1.0);
        check("gp_point_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_point_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_point_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.4800296861469613,
            e20: -0.2069490639060305,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3330612462158198,
            e01: -1.5181927651550873,
            e20: -0.7235727854359422,
            e12: -0.4169221011113215,
        };
        let r = lib::gp_point_motor(a0, a1);
        check("gp_point_motor", "s", r.s, 0.0, 1.0);
        check("gp_point_motor", "e01", r.e01, 0.2461609240354, 1.0);
        check("gp_point_motor", "e20", r.e20, 0.1312082722165, 1.0);
        check("gp_point_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_line_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Line {
            e0: 0.14460055779299383,
            e1: -0.6128122680303174,
            e2: -0.9923940840510646,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -0.5793141738677782,
            e20: -0.8507100176385621,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_point_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Point {
            e01: -0.19790237551410317,
            e20: 1.2498086873978265,
            e12: 0.2202605075142211,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -1.0781615064002779,
            e20: -0.18753185856076826,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Rotor {
            s: -0.9235780606572359,
            e12: 0.32735486519043266,
        };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_rotor", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 1.3915992507341641,
            e20: -0.2589927608127258,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_rotor", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Translator {
            s: -0.3737522268704439,
            e01: 1.1194405705746766,
            e20: -0.33689769018927695,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 1.406782476395419,
            e20: 0.41907384752832855,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Motor {
            s: -0.6516095246864303,
            e01: 1.176906655454595,
            e20: -0.7236026158638014,
            e12: -0.3622967180710862,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_motor", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -0.33068419807763094,
            e20: -2.2786490622652584,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_motor", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Line {
            e0: 1.055263537228982,
            e1: 0.025311724596118922,
            e2: -0.013919402842573406,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1972271248522095,
            e12: 0.47391447077236587,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Point {
            e01: -2.8235819889662293,
            e20: 2.0655581416536886,
            e12: -0.9332765568315,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "s", r.s, 0.0, 1.0);
        check("gp_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.8822785520314871,
            e12: -0.7361065634977514,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "s", r.s, 0.0, 1.0);
        check("gp_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Direction {
            e01: -0.6076320993725646,
            e20: 0.5541713498885081,
        };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.13164506634304052,
            e12: -1.3536957983958917,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Rotor {
            s: 0.3818276403698387,
            e12: -0.32760421419691527,
        };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.4895238388392673,
            e12: 1.0827126570318226,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Translator {
            s: 0.5127075957264252,
            e01: 0.03176249871914957,
            e20: 0.9352373373835082,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.04171831859315828,
            e12: -0.2240258531496456,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Motor {
            s: -1.0869316968343847,
            e01: -0.03013123403915896,
            e20: 0.06860140027120394,
            e12: -0.6247026880043828,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 1.053664460892156,
            e12: 0.8315810053722522,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.36362174823762716,
            e1: -0.7619409255185338,
            e2: 0.5334144361611429,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_line", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_line", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.0378451881512976,
            e01: 0.36007973805982235,
            e20: 0.05977293491823929,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_line", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_line", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Point {
            e01: -1.1549699294878488,
            e20: 0.68339667646353,
            e12: -0.977125354539463,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_point", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.6353804175490939,
            e01: -1.717767190808569,
            e20: 0.6330865847985871,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_point", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.7137747065512831,
            e20: 1.7293175133771859,
        };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.183846593199964,
            e01: 0.19798564603184954,
            e20: 1.7544953386965003,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.32758640949342205,
            e12: 2.029447367094643,
        };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.5115234069863686,
            e01: 1.691849640824414,
            e20: 0.6937028265105131,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Translator {
            s: 2.1694677741048105,
            e01: 0.2786062907444326,
            e20: -1.8021471730036913,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.3418835064382548,
            e01: 0.8733774599516081,
            e20: -0.32618548754170634,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.016056869732132,
            e01: -0.09227967293576635,
            e20: -1.0415145101009238,
            e12: -0.8434613427501829,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3983146621626861,
            e01: 0.21768880951247668,
            e20: 0.21082391589488544,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.40784137826233097,
            e1: -1.024324176928646,
            e2: 1.2160493464863888,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6978553224923449,
            e01: 0.1946274885174101,
            e20: -0.8963555413813049,
            e12: -0.9807743926948755,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -1.4041768086001416,
            e20: 0.4536733256890533,
            e12: -1.788851981429504,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "s", r.s, 0.0, 1.0);
        check("gp_motor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_point", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.2098908595156743,
            e01: -0.5500213523635825,
            e20: -0.5044508614165576,
            e12: -0.0362436782651349,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "s", r.s, 0.0, 1.0);
        check("gp_motor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_point", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.5389610232864117,
            e20: 0.4186467537396977,
        };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.12682376336986198,
            e01: 0.8815805568240006,
            e20: -0.04183349018883712,
            e12: -0.5558050584577089,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.3433775736878486,
            e12: 0.09836534940718868,
        };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.00303419235292561,
            e01: 0.03446923832555428,
            e20: 1.4864044379930674,
            e12: -1.2671959630885363,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.0037001521590379,
            e01: -0.10594470318701578,
            e20: 0.14524804376561248,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6674809806087436,
            e01: -0.08125282892358746,
            e20: 1.6709912565159806,
            e12: -0.5109060498912029,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3006691865178324,
            e01: 0.012904339105756809,
            e20: -0.3783289565857901,
            e12: 1.969872130044398,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.0319731497029578,
            e01: -1.8980610120899108,
            e20: 0.6683716222079061,
            e12: 1.4734652692363153,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.561728318307212,
            e1: -0.501239113261735,
            e2: -0.841882489035582,
        };
        let r = lib::wedge_line_line(a0, a1);
        check("wedge_line_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_line_line", "e20", r.e20, 0.0, 1.0);
        check("wedge_line_line", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.563133556475748,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: 1.876893648644292,
            e1: 0.03783875735879665,
            e2: 0.6698689340848136,
        };
        let r = lib::wedge_line_line(a0, a1);
        check(
            "wedge_line_line",
            "e01",
            r.e01,
            0.05914703136288,
            1.047094609309,
        );
        check(
            "wedge_line_line",
            "e20",
            r.e20,
            -1.047094609309,
            1.047094609309,
        );
        check("wedge_line_line", "e12", r.e12, 0.0, 1.047094609309);
    }
}

#[test]
fn wedge_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.37248199205865146,
            e20: 2.4351770518283273,
            e12: 1.0019388123291681,
        };
        let r = lib::wedge_line_point(a0, a1);
        check("wedge_line_point", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.28646859052120444,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.8734585190317153,
            e20: -0.6963522901456344,
            e12: -0.5189902908202784,
        };
        let r = lib::wedge_line_point(a0, a1);
        check("wedge_line_point", "e012", r.e012, -0.1486744171055, 1.0);
    }
}

#[test]
fn wedge_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.23279233421853615,
            e20: -0.9731345357527174,
        };
        let r = lib::wedge_line_direction(a0, a1);
        check("wedge_line_direction", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.2536938913880955,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: 1.5021232232299757,
            e20: -1.0994340292090128,
        };
        let r = lib::wedge_line_direction(a0, a1);
        check("wedge_line_direction", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.23222976402809,
            e12: 0.48773769298773856,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_rotor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.4864765522332333,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.437081172367019,
            e12: -0.06571421474660505,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "e0", r.e0, 0.6497109141462, 1.0);
        check("wedge_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_rotor", "e012", r.e012, -0.09768263936925, 1.0);
    }
}

#[test]
fn wedge_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.33481134387807154,
            e01: -1.6030844021543507,
            e20: -2.724020169615701,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_translator", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 2.8872563447768207,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.18948941488454385,
            e01: 0.30024721234923435,
            e20: -0.5010873359215948,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "e0", r.e0, 0.5471045153934, 1.0);
        check("wedge_line_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_translator", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.8196138111075209,
            e01: -0.6863843583939283,
            e20: -0.4103999520830869,
            e12: 1.5882969838194816,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_motor", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_motor", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_motor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.6797592856424393,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.838000889563725,
            e01: 0.13763488012182643,
            e20: -2.007837228240007,
            e12: 0.7604134682416512,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "e0", r.e0, 1.2493981717, 1.2493981717);
        check("wedge_line_motor", "e1", r.e1, 0.0, 1.2493981717);
        check("wedge_line_motor", "e2", r.e2, 0.0, 1.2493981717);
        check(
            "wedge_line_motor",
            "e012",
            r.e012,
            -0.5168981159648,
            1.2493981717,
        );
    }
}

#[test]
fn wedge_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.3176763231758989,
            e1: 0.04674089214097695,
            e2: -0.5489084374791552,
        };
        let r = lib::wedge_point_line(a0, a1);
        check("wedge_point_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.13474043077890632,
            e20: 1.0307841199746075,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.3097262653313734,
            e1: 0.39499799443949307,
            e2: -0.707469900162651,
        };
        let r = lib::wedge_point_line(a0, a1);
        check("wedge_point_line", "e012", r.e012, 0.5024824592011, 1.0);
    }
}

#[test]
fn wedge_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.20268967216680253,
            e12: 0.5182563014897212,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check("wedge_point_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_point_rotor", "e20", r.e20, 0.0, 1.0);
        check("wedge_point_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -1.1850184462977322,
            e20: 1.052490277758671,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.3647167335825633,
            e12: -1.0412006436681585,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check("wedge_point_rotor", "e01", r.e01, 0.4321960569688, 1.0);
        check("wedge_point_rotor", "e20", r.e20, -0.3838608162315, 1.0);
        check("wedge_point_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.5964246823068169,
            e01: -0.2681206037328987,
            e20: -0.07363385195970534,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check("wedge_point_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_point_translator", "e20", r.e20, 0.0, 1.0);
        check("wedge_point_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.686007794454417,
            e20: -0.6589703992923327,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.13135156450810848,
            e01: -0.5104658049412645,
            e20: -0.5329521318494547,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check(
            "wedge_point_translator",
            "e01",
            r.e01,
            -0.09010819706634,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e20",
            r.e20,
            -0.08655679291158,
            1.0,
        );
        check("wedge_point_translator", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.6795874129172051,
            e01: 0.1640222415100402,
            e20: -1.6469912086548417,
            e12: 0.11755526799036785,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_point_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_point_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.4032748822260668,
            e20: -0.5651789603083673,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.47931455310472565,
            e01: -0.27619844086160766,
            e20: 0.158231288340648,
            e12: -0.09842108969085857,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e01", r.e01, -0.1932955199525, 1.0);
        check("wedge_point_motor", "e20", r.e20, 0.2708985007844, 1.0);
        check("wedge_point_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_line_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Line {
            e0: -0.007489334132680835,
            e1: 0.12603936686622036,
            e2: -0.483882767068719,
        };
        let r = lib::wedge_direction_line(a0, a1);
        check("wedge_direction_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 1.1117353210554168,
            e20: 1.238532640509171,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::wedge_direction_line(a0, a1);
        check("wedge_direction_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Rotor {
            s: 0.386287780932477,
            e12: -0.07477213648556837,
        };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_rotor", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 0.4674865628619137,
            e20: -0.0175562080865086,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_rotor", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Translator {
            s: -0.3645175885919827,
            e01: -0.2895748031921118,
            e20: -0.44211939221359126,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 0.3452609914646468,
            e20: -1.3139827262205852,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Motor {
            s: 1.364275594495758,
            e01: -1.2168841771864096,
            e20: -0.1080675668214745,
            e12: 0.4489204317503866,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_motor", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -0.1603332847865951,
            e20: 0.24851868507993088,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_direction_motor", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Line {
            e0: 0.252576842986156,
            e1: -0.6628774293112192,
            e2: 1.9510834632009133,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.25533361457829495,
            e12: 0.8399930076758572,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Point {
            e01: 0.29560447632387843,
            e20: 1.7048547891600239,
            e12: 0.6209608620971563,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2975158288120973,
            e12: 0.9595298690132,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Direction {
            e01: -0.6101582080751038,
            e20: -1.2594857446813648,
        };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.3476037389343942,
            e12: -0.15516117140552665,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Rotor {
            s: 0.3715450151872988,
            e12: -0.5121508022095974,
        };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.5230395204573726,
            e12: -0.08234629013534553,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Translator {
            s: -2.18617331039682,
            e01: 0.013568425910739755,
            e20: 0.18922122176331882,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.4712179586274425,
            e12: -0.3638137045244154,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Motor {
            s: -0.22826263523461635,
            e01: 0.5018887596838991,
            e20: -0.13447195908752974,
            e12: -0.30915164411557056,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.39565309717428687,
            e12: -1.0524894329866763,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.3755182868951544,
            e1: -0.9010600760586344,
            e2: 0.06974533496103935,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.6374083263141108,
            e01: -2.427677912401754,
            e20: 1.2893412163118154,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.1270800203647597,
            e20: -0.3679198482283702,
            e12: 0.6262838829886289,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3532319442745782,
            e01: 0.32390558278441595,
            e20: -0.21108641733920488,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Direction {
            e01: -1.7736172526111864,
            e20: -0.1259897980101855,
        };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3588579404482454,
            e01: -0.25842418487109176,
            e20: -1.5488037945452788,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.8884815359763896,
            e12: 0.7123153529828263,
        };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3778098233676309,
            e01: 0.3166224718136298,
            e20: 1.0316155551744333,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.84749774630179,
            e01: 0.4950792928147724,
            e20: 0.3914909106920125,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.12407463147984814,
            e01: -1.7056265073643964,
            e20: -0.5278475113046511,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.9559050637404808,
            e01: 0.5747361012668156,
            e20: 0.041635485409485876,
            e12: 0.44462936819327337,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.27065562093017603,
            e01: 0.40249676432789766,
            e20: -1.0031306753473217,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.31843236770616123,
            e1: -0.46103607456296897,
            e2: 1.2334092779828585,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_line", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.2509093502679338,
            e01: 0.1378019641129503,
            e20: 0.7238198266911693,
            e12: -0.5376403324161764,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_line", "e012", r.e012, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.922177802196295,
            e20: 0.4845936230365106,
            e12: 0.4101068449724156,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.06770844344313787,
            e01: 0.4489105525153197,
            e20: -0.49168892394233715,
            e12: -0.4291454867988401,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_point", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.3354565015224786,
            e20: 1.8038060599524526,
        };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4966926526087747,
            e01: 0.5098069810594883,
            e20: 0.06619837263192968,
            e12: 2.536788156109517,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.12315318833748944,
            e12: -0.8208695388763154,
        };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.1334633653545645,
            e01: -0.51972615393443,
            e20: 0.5153889413431275,
            e12: 0.9249822519387763,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.3179112650123253,
            e01: -0.48436103823768795,
            e20: -0.6560869720692625,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.031872005279268,
            e01: -0.73168926807031,
            e20: 0.947212918133806,
            e12: -0.29961014273535264,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.2971612716839678,
            e01: -0.09577381691049335,
            e20: 1.12995251087933,
            e12: -0.056112837756340433,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.15463547387368776,
            e01: 0.29507479783224905,
            e20: 0.9217730051475238,
            e12: 0.09865738271984296,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn join_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: -1.9880102444522696,
            e20: 0.6671113182391302,
            e12: -1.5893506448000472,
        };
        let r = lib::join_line_point(a0, a1);
        check("join_line_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.8536770648913079,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.4855373060313959,
            e20: 0.06079235780968976,
            e12: 1.094445591695179,
        };
        let r = lib::join_line_point(a0, a1);
        check("join_line_point", "s", r, -0.9343031004016, 1.0);
    }
}

#[test]
fn join_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.32140169173110067,
            e20: -0.08634322810083925,
        };
        let r = lib::join_line_direction(a0, a1);
        check("join_line_direction", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.114370001549056,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.9693652614448516,
            e20: -0.03507783255429884,
        };
        let r = lib::join_line_direction(a0, a1);
        check("join_line_direction", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.90230629722539,
            e12: -1.047686162465766,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.31102269122056725,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: -2.26276022754777,
            e12: -0.96474984863115,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r, -0.3000590942759, 1.0);
    }
}

#[test]
fn join_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: -2.370373457460943,
            e01: -0.5381680655371756,
            e20: -0.44056251165216587,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.8663590250889696,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.028986435283305145,
            e01: 1.0038475685327102,
            e20: -1.7115418406765108,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.6462426220347076,
            e01: -0.005807569422161414,
            e20: 1.9695910611453942,
            e12: 0.0050457858629812434,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.4696001009426756,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.9703476828633334,
            e01: 1.9947189762356166,
            e20: -0.8296284497419628,
            e12: -0.08191443085859997,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r, -0.1203814558585, 1.0);
    }
}

#[test]
fn join_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.6488786188729803,
            e1: -0.8755525919317263,
            e2: 2.3985026528055395,
        };
        let r = lib::join_point_line(a0, a1);
        check("join_point_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.33995406109318976,
            e20: -0.17535497802102729,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.28203094518324046,
            e1: 0.8089746356756677,
            e2: -0.5467171487494733,
        };
        let r = lib::join_point_line(a0, a1);
        check("join_point_line", "s", r, 0.0440009855282, 1.0);
    }
}

#[test]
fn join_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -1.2781407583056212,
            e20: -0.20645289343265905,
            e12: 0.8738680933164041,
        };
        let r = lib::join_point_point(a0, a1);
        check("join_point_point", "e0", r.e0, 0.0, 1.0);
        check("join_point_point", "e1", r.e1, 0.0, 1.0);
        check("join_point_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.595870776429054,
            e20: -0.5147891761448499,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.8665927858743654,
            e20: -1.91786443953973,
            e12: 0.4439145907805495,
        };
        let r = lib::join_point_point(a0, a1);
        check(
            "join_point_point",
            "e0",
            r.e0,
            -2.103701135112,
            2.103701135112,
        );
        check(
            "join_point_point",
            "e1",
            r.e1,
            -0.2645157318766,
            2.103701135112,
        );
        check(
            "join_point_point",
            "e2",
            r.e2,
            0.2285224264666,
            2.103701135112,
        );
    }
}

#[test]
fn join_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.3319657900591233,
            e20: -1.9501225896494663,
        };
        let r = lib::join_point_direction(a0, a1);
        check("join_point_direction", "e0", r.e0, 0.0, 1.0);
        check("join_point_direction", "e1", r.e1, 0.0, 1.0);
        check("join_point_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.07478969764327147,
            e20: 0.1234469165541499,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.07693118590161158,
            e20: -0.7485677849384675,
        };
        let r = lib::join_point_direction(a0, a1);
        check("join_point_direction", "e0", r.e0, -0.06548207598745, 1.0);
        check("join_point_direction", "e1", r.e1, 0.0, 1.0);
        check("join_point_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.9338559233336123,
            e12: -0.47655339106715633,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_point_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_point_rotor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.34884538473446175,
            e20: 2.9511988065742987,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.8386584774044223,
            e12: -1.5667690777182068,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 4.623847032339);
        check(
            "join_point_rotor",
            "e1",
            r.e1,
            0.5465601617067,
            4.623847032339,
        );
        check(
            "join_point_rotor",
            "e2",
            r.e2,
            4.623847032339,
            4.623847032339,
        );
    }
}

#[test]
fn join_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.005771750799017301,
            e01: -0.4349193440617005,
            e20: 0.952937694699448,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, 0.0, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.23197002201292913,
            e20: 0.13879989314694538,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.0125249315601843,
            e01: 0.8474378158763205,
            e20: 0.4500650794161335,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, 0.2220258846717, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.7279913915146037,
            e01: -0.40937754397311005,
            e20: -0.6884266359157796,
            e12: 0.5250375787951623,
        };
        let r = lib::join_point_motor(a0, a1);
        check("join_point_motor", "e0", r.e0, 0.0, 1.0);
        check("join_point_motor", "e1", r.e1, 0.0, 1.0);
        check("join_point_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 1.0630615207029575,
            e20: -1.6354800310684683,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3025058014364285,
            e01: -0.3002626565547277,
            e20: -0.8169823641211953,
            e12: 0.474232606661505,
        };
        let r = lib::join_point_motor(a0, a1);
        check(
            "join_point_motor",
            "e0",
            r.e0,
            1.359576093261,
            1.359576093261,
        );
        check(
            "join_point_motor",
            "e1",
            r.e1,
            0.5041384360045,
            1.359576093261,
        );
        check(
            "join_point_motor",
            "e2",
            r.e2,
            0.7755979582764,
            1.359576093261,
        );
    }
}

#[test]
fn join_direction_line_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Line {
            e0: 0.262852954370319,
            e1: -1.3055297912627257,
            e2: -0.15580275166741991,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -1.9056031481457865,
            e20: -1.0996586558410397,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_direction_point_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Point {
            e01: -0.8059399201795583,
            e20: 0.16307841868899772,
            e12: -0.6761565862105889,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e0", r.e0, 0.0, 1.0);
        check("join_direction_point", "e1", r.e1, 0.0, 1.0);
        check("join_direction_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 1.916227946008477,
            e20: -1.4228821495956274,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e0", r.e0, 0.0, 1.0);
        check("join_direction_point", "e1", r.e1, 0.0, 1.0);
        check("join_direction_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_direction_direction_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Direction {
            e01: -0.8005103150213265,
            e20: 1.5647340522663622,
        };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "e0", r.e0, 0.0, 1.0);
        check("join_direction_direction", "e1", r.e1, 0.0, 1.0);
        check("join_direction_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 2.1797030857878883,
            e20: 0.29553753000474736,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "e0", r.e0, 0.0, 1.0);
        check("join_direction_direction", "e1", r.e1, 0.0, 1.0);
        check("join_direction_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Rotor {
            s: -0.3327583016938094,
            e12: 0.06917372931791411,
        };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: 0.09116202875113351,
            e20: -0.5598994502708262,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Translator {
            s: 0.6067719577109809,
            e01: 0.37754376158536357,
            e20: 0.24741234850544247,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -0.02079642048411065,
            e20: 0.4197525120537918,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction { e01: 0.0, e20: 0.0 };
        let a1 = lib::Motor {
            s: 1.4126304762655675,
            e01: 1.134897879968172,
            e20: -0.13574068162523842,
            e12: -0.0616954700803493,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e01: -0.5360884141641259,
            e20: -0.4143452671696902,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Line {
            e0: 0.4412577828746863,
            e1: -0.915316057453944,
            e2: -0.860264429883542,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.0196082541620766,
            e12: 1.2934641900485222,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Point {
            e01: -0.695897392713629,
            e20: -0.38802154101436004,
            e12: -0.6926930768657964,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1396036536229892,
            e12: 0.5799798204571356,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Direction {
            e01: 0.5172173402503769,
            e20: -0.647147849985841,
        };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.23513471792866986,
            e12: -0.9984718111826351,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Translator {
            s: -0.08780175794442355,
            e01: 0.456301334411597,
            e20: 0.3466520022284234,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.6061709556518169,
            e12: 0.746113609286704,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Motor {
            s: -1.1169848421013402,
            e01: -1.2705098928067633,
            e20: -1.3187922326633619,
            e12: 1.305032801269177,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.1526895241621337,
            e12: -1.387870416717619,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_motor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.11984978973479027,
            e1: 0.58152070777444,
            e2: 0.8992257288967492,
        };
        let r = lib::join_translator_line(a0, a1);
        check("join_translator_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.00026140620816333693,
            e01: 0.06875676395953571,
            e20: -1.1056509677882385,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::join_translator_line(a0, a1);
        check("join_translator_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Point {
            e01: 2.552651559435344,
            e20: 0.09072264900348873,
            e12: 0.5482157661970015,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 2.678212981927465,
            e01: -0.6807853424156004,
            e20: -0.6406077537998575,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Direction {
            e01: -1.1487882509233123,
            e20: -1.5210837335919782,
        };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7717349876463125,
            e01: 0.3852907809231748,
            e20: -0.11361809846339772,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.3509430135369723,
            e12: 0.2185364844027545,
        };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_rotor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.17647000453700445,
            e01: 0.7407653164250789,
            e20: -1.948006645403988,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_rotor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Translator {
            s: -3.025866812274733,
            e01: 0.5065426523903093,
            e20: 0.9215860778914554,
        };
        let r = lib::join_translator_translator(a0, a1);
        check("join_translator_translator", "e0", r.e0, 0.0, 1.0);
        check("join_translator_translator", "e1", r.e1, 0.0, 1.0);
        check("join_translator_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.19485571957087508,
            e01: 1.9041036557149555,
            e20: 0.6031792142185581,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::join_translator_translator(a0, a1);
        check("join_translator_translator", "e0", r.e0, 0.0, 1.0);
        check("join_translator_translator", "e1", r.e1, 0.0, 1.0);
        check("join_translator_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.4580380295742963,
            e01: 0.18525182370726687,
            e20: 1.010418401979866,
            e12: 0.015588309004218138,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_motor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.25646547370047723,
            e01: 1.632746726197633,
            e20: -1.782379172383748,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_motor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_motor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.4626741402941363,
            e1: -1.4576950044737225,
            e2: -0.06283225544229769,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.4296186400751898,
            e01: 3.5559877372939988,
            e20: -0.9939959212777794,
            e12: 1.0842517361317585,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.1811334107572986,
            e20: 2.021526212630443,
            e12: -0.02787641899793503,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.39754144183698986,
            e01: -0.894983210804852,
            e20: 1.4112047614330356,
            e12: -2.125034339422745,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.8807344364041595,
            e20: 1.0992723810788494,
        };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2.0390991694026175,
            e01: 0.508630986412718,
            e20: 0.4484412439187771,
            e12: -1.384193670395036,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.2962848560286689,
            e12: -0.10300874891201223,
        };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_rotor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4265002231998973,
            e01: 0.6013741621017237,
            e20: 2.0423247579088684,
            e12: -1.16359000042065,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_rotor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.7833661242648206,
            e01: 1.1437577218088855,
            e20: -0.5467577155876738,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_motor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_motor_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.24182524609636583,
            e01: 0.7991497318618174,
            e20: 1.242201194065527,
            e12: 0.2109640754542439,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_motor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_motor_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn join_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.0497083189579433,
            e01: -0.05697862192783498,
            e20: 2.1548950182028466,
            e12: 0.10277310826458791,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5794421218086285,
            e01: 0.7709006634139434,
            e20: 1.0453516344930724,
            e12: 1.144000199779164,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_motor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.7604811511762669,
            e1: -0.6951347751542578,
            e2: 0.10220893267819442,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.3996261379445854,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Line {
            e0: -0.49045719974796737,
            e1: 0.2662768051706039,
            e2: 1.9626336068662105,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.8099367875875383,
            e20: 1.0621549996541912,
            e12: 1.3293865267663638,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.3101093464333782,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.0948388941034706,
            e20: 0.8631751570864142,
            e12: -1.1507003027383584,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.9175164401622938,
            e20: 1.7454598511972248,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.6163570702180278,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.4432778548691274,
            e20: -0.84131963634062,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.4305735844270367,
            e12: 0.009624075676553797,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_rotor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.32418327038085193,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.5417046488671061,
            e12: -0.21603169470304528,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_rotor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.4081553370111597,
            e01: 0.4066783762087341,
            e20: -0.5364106398327396,
        };
        let r = lib::lc_line_translator(a0, a1);
        check("lc_line_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_line_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_line_translator", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.366434260786641,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Translator {
            s: 2.6449236334172777,
            e01: 1.8476569141384303,
            e20: 0.9794451499200406,
        };
        let r = lib::lc_line_translator(a0, a1);
        check("lc_line_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_line_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_line_translator", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.18271101214569743,
            e01: -1.0682767643609876,
            e20: -0.17604434773652683,
            e12: 0.7837180477848076,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_motor", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 0.553337083671117,
            e1: 0.0,
            e2: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.5013557656670332,
            e01: 0.28191206706322763,
            e20: 1.0961126352756534,
            e12: 0.6004662370746537,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_motor", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.7690587209990192,
            e20: -0.08891142448865992,
            e12: 0.3723088422482083,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.6335091346796996,
            e20: 0.10917227082891451,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.47734481638052173,
            e20: -1.7858758813292637,
            e12: 0.260668416425268,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.9826388630773549,
            e12: -0.36070085931970314,
        };
        let r = lib::lc_point_rotor(a0, a1);
        check("lc_point_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -0.43254169136933435,
            e20: -2.6968958028941445,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.17389675200437804,
            e12: -1.3508998719674918,
        };
        let r = lib::lc_point_rotor(a0, a1);
        check("lc_point_rotor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.0841963909301913,
            e01: -1.738254759288201,
            e20: -0.7269336532870696,
            e12: 0.356660863584162,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 1.7377243654636392,
            e20: 0.6310021402763086,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.3235372957032732,
            e01: -0.643834001753635,
            e20: -0.02515913483126862,
            e12: 0.49698284974421586,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Line {
            e0: -0.13675995481605732,
            e1: 0.44637676759135914,
            e2: -0.328198365313,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_line", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.5471921847364388,
            e12: -1.7176212159987432,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Point {
            e01: 0.813181321924841,
            e20: 1.6856881531305172,
            e12: -0.2893390631038441,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "s", r.s, 0.0, 1.0);
        check("lc_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("lc_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2580148407474071,
            e12: -1.437570625458676,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "s", r.s, 0.0, 1.0);
        check("lc_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_point", "e20", r.e20, 0.0, 1.0);
        check("lc_rotor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Direction {
            e01: -1.6396625869769192,
            e20: 1.4966390138510857,
        };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.4155848566618901,
            e12: -1.1953221996967,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Rotor {
            s: 0.12972788564176857,
            e12: -1.9378117188476929,
        };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.20870858831386732,
            e12: -0.796028147440855,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Translator {
            s: -0.32636300895709447,
            e01: -1.6129324251229544,
            e20: 1.14055085262668,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1438020110553664,
            e12: 1.214440855575709,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let a1 = lib::Motor {
            s: 1.472335575151924,
            e01: -0.8230658873457211,
            e20: -0.39582090561837546,
            e12: 1.003413899845045,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.41644448718790317,
            e12: -0.06379970429593111,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.20182928181134516,
            e1: 0.8242767121368613,
            e2: -0.3330384429898435,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_line", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_line", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.210161297803114,
            e01: 0.970139600586284,
            e20: -0.4636940762340334,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_line", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Point {
            e01: 0.4760670773217467,
            e20: 0.09349831945918775,
            e12: -2.448496037753373,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_point", "e20", r.e20, 0.0, 1.0);
        check("lc_translator_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7638325529853376,
            e01: -2.0804420445824134,
            e20: -0.03165660367133652,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_point", "e20", r.e20, 0.0, 1.0);
        check("lc_translator_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.1596061594858653,
            e20: 1.0330245832445768,
        };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.4104637718272035,
            e01: 0.21136643771572966,
            e20: 1.047529509526719,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.22549945026368926,
            e12: -0.47803004400386906,
        };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.10335143324163089,
            e01: -0.5781254744269334,
            e20: 0.5610597075722398,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.3269608979305642,
            e01: 1.2379337685507297,
            e20: -0.13632904326768233,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.13315662338958834,
            e01: 1.033195866882996,
            e20: -0.943529631810426,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.9310206582477372,
            e01: 1.0520979125200856,
            e20: -0.5567755988283576,
            e12: -1.5287233906413356,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.8307701357164106,
            e01: 0.8940817891220629,
            e20: 0.0538647913201606,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.32746533914541126,
            e1: 0.7898588482348071,
            e2: 1.2452236320898056,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_line", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5835686490076353,
            e01: 0.3148086301877485,
            e20: -0.7165075846559182,
            e12: 0.8382489393504294,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.9105080963062847,
            e20: 0.7490603497604191,
            e12: -0.774951636999134,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "s", r.s, 0.0, 1.0);
        check("lc_motor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_point", "e20", r.e20, 0.0, 1.0);
        check("lc_motor_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.9301819005953013,
            e01: -1.4593888445026282,
            e20: -0.8059298261975808,
            e12: -0.016628452914381985,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "s", r.s, 0.0, 1.0);
        check("lc_motor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_point", "e20", r.e20, 0.0, 1.0);
        check("lc_motor_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 0.3184423677374248,
            e20: -0.48733752685127374,
        };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5072992652277534,
            e01: -0.09278409422977518,
            e20: -0.08820604165098682,
            e12: 0.9829593440833626,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.8313521806256644,
            e12: 0.745449317925495,
        };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5492954560383618,
            e01: -0.8684449228867266,
            e20: 1.9193177750095134,
            e12: 0.268391063719782,
        };
        let a1 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.499206769602184,
            e01: -1.8627090311342547,
            e20: 0.9928243840681864,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.11441303273010674,
            e01: -0.20944452899002647,
            e20: 0.2637690480006494,
            e12: 1.4650172913565136,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.2881660190046858,
            e01: -0.3399156409884164,
            e20: 1.0389418681775788,
            e12: -0.03493433275513896,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.26565886281745615,
            e01: 0.2644379906708179,
            e20: -0.10071435737814244,
            e12: 0.1713957905579878,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e20", r.e20, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn motor_on_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 1.6041715945249428,
            e1: 0.8855670427857935,
            e2: 0.23020111685422603,
        };
        let r = lib::motor_on_line(a0, a1);
        check("motor_on_line", "e0", r.e0, 1.604171594525, 1.604171594525);
        check("motor_on_line", "e1", r.e1, 0.8855670427858, 1.604171594525);
        check("motor_on_line", "e2", r.e2, 0.2302011168542, 1.604171594525);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 1.6154875960883899,
            e20: -0.8394221769054702,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e0: 0.6417530803952202,
            e1: -0.9222245563048217,
            e2: -0.5633366412662848,
        };
        let r = lib::motor_on_line(a0, a1);
        check("motor_on_line", "e0", r.e0, -3.283686122127, 3.283686122127);
        check(
            "motor_on_line",
            "e1",
            r.e1,
            -0.9222245563048,
            3.283686122127,
        );
        check(
            "motor_on_line",
            "e2",
            r.e2,
            -0.5633366412663,
            3.283686122127,
        );
    }
}

#[test]
fn motor_on_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: 1.0689556659434467,
            e20: -0.43508732269685935,
            e12: -0.044091228541283514,
        };
        let r = lib::motor_on_point(a0, a1);
        check(
            "motor_on_point",
            "e01",
            r.e01,
            1.068955665943,
            1.068955665943,
        );
        check(
            "motor_on_point",
            "e20",
            r.e20,
            -0.4350873226969,
            1.068955665943,
        );
        check(
            "motor_on_point",
            "e12",
            r.e12,
            -0.04409122854128,
            1.068955665943,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.9122978088387586,
            e20: 1.6162537961155312,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e01: -0.4482932593647644,
            e20: 0.11980227129179269,
            e12: 0.09250514702324703,
        };
        let r = lib::motor_on_point(a0, a1);
        check("motor_on_point", "e01", r.e01, -0.1492696692917, 1.0);
        check("motor_on_point", "e20", r.e20, -0.04898221457944, 1.0);
        check("motor_on_point", "e12", r.e12, 0.09250514702325, 1.0);
    }
}

#[test]
fn motor_on_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: -0.44875893073942086,
            e20: 1.5246841815339645,
        };
        let r = lib::motor_on_direction(a0, a1);
        check(
            "motor_on_direction",
            "e01",
            r.e01,
            -0.4487589307394,
            1.524684181534,
        );
        check(
            "motor_on_direction",
            "e20",
            r.e20,
            1.524684181534,
            1.524684181534,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.7171063640756151,
            e20: -0.32987307187191567,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e01: 1.4139969889946178,
            e20: 0.6665991757294857,
        };
        let r = lib::motor_on_direction(a0, a1);
        check(
            "motor_on_direction",
            "e01",
            r.e01,
            1.413996988995,
            1.413996988995,
        );
        check(
            "motor_on_direction",
            "e20",
            r.e20,
            0.6665991757295,
            1.413996988995,
        );
    }
}

#[test]
fn rotor_on_line_matches_reference() {
    {
        let a0 = lib::Rotor { s: 1.0, e12: 0.0 };
        let a1 = lib::Line {
            e0: -0.36647269073763233,
            e1: 0.7759759643351339,
            e2: 0.5152288043889519,
        };
        let r = lib::rotor_on_line(a0, a1);
        check("rotor_on_line", "e0", r.e0, -0.3664726907376, 1.0);
        check("rotor_on_line", "e1", r.e1, 0.7759759643351, 1.0);
        check("rotor_on_line", "e2", r.e2, 0.515228804389, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.6022902965429136,
            e12: 0.7982771440359854,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::rotor_on_line(a0, a1);
        check("rotor_on_line", "e0", r.e0, 0.0, 1.0);
        check("rotor_on_line", "e1", r.e1, 0.0, 1.0);
        check("rotor_on_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_point_matches_reference() {
    {
        let a0 = lib::Rotor { s: 1.0, e12: 0.0 };
        let a1 = lib::Point {
            e01: -0.21116812818848116,
            e20: -0.08465524856315085,
            e12: 0.30491422069547364,
        };
        let r = lib::rotor_on_point(a0, a1);
        check("rotor_on_point", "e01", r.e01, -0.2111681281885, 1.0);
        check("rotor_on_point", "e20", r.e20, -0.08465524856315, 1.0);
        check("rotor_on_point", "e12", r.e12, 0.3049142206955, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.9867353428923893,
            e12: 0.1623371894762217,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::rotor_on_point(a0, a1);
        check("rotor_on_point", "e01", r.e01, 0.0, 1.0);
        check("rotor_on_point", "e20", r.e20, 0.0, 1.0);
        check("rotor_on_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_direction_matches_reference() {
    {
        let a0 = lib::Rotor { s: 1.0, e12: 0.0 };
        let a1 = lib::Direction {
            e01: 1.1645345841954031,
            e20: 0.7578541904593807,
        };
        let r = lib::rotor_on_direction(a0, a1);
        check(
            "rotor_on_direction",
            "e01",
            r.e01,
            1.164534584195,
            1.164534584195,
        );
        check(
            "rotor_on_direction",
            "e20",
            r.e20,
            0.7578541904594,
            1.164534584195,
        );
    }
    {
        let a0 = lib::Rotor {
            s: 0.5834065323084078,
            e12: -0.8121802866727796,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::rotor_on_direction(a0, a1);
        check("rotor_on_direction", "e01", r.e01, 0.0, 1.0);
        check("rotor_on_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn translator_on_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
        };
        let a1 = lib::Line {
            e0: 1.820177011474455,
            e1: -1.110508210371185,
            e2: 1.5588691110189217,
        };
        let r = lib::translator_on_line(a0, a1);
        check(
            "translator_on_line",
            "e0",
            r.e0,
            1.820177011474,
            1.820177011474,
        );
        check(
            "translator_on_line",
            "e1",
            r.e1,
            -1.110508210371,
            1.820177011474,
        );
        check(
            "translator_on_line",
            "e2",
            r.e2,
            1.558869111019,
            1.820177011474,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 1.0730792044988655,
            e20: -2.037239832539025,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::translator_on_line(a0, a1);
        check("translator_on_line", "e0", r.e0, 0.0, 1.0);
        check("translator_on_line", "e1", r.e1, 0.0, 1.0);
        check("translator_on_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn translator_on_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
        };
        let a1 = lib::Point {
            e01: -0.08971913033912979,
            e20: 0.7645057748216035,
            e12: 0.5416132044255559,
        };
        let r = lib::translator_on_point(a0, a1);
        check("translator_on_point", "e01", r.e01, -0.08971913033913, 1.0);
        check("translator_on_point", "e20", r.e20, 0.7645057748216, 1.0);
        check("translator_on_point", "e12", r.e12, 0.5416132044256, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -1.024052644802097,
            e20: -1.6558555390911895,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::translator_on_point(a0, a1);
        check("translator_on_point", "e01", r.e01, 0.0, 1.0);
        check("translator_on_point", "e20", r.e20, 0.0, 1.0);
        check("translator_on_point", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn translator_on_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e20: -0.0,
        };
        let a1 = lib::Direction {
            e01: -1.035590382995898,
            e20: -0.5968683302268676,
        };
        let r = lib::translator_on_direction(a0, a1);
        check(
            "translator_on_direction",
            "e01",
            r.e01,
            -1.035590382996,
            1.035590382996,
        );
        check(
            "translator_on_direction",
            "e20",
            r.e20,
            -0.5968683302269,
            1.035590382996,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -1.0929359155809575,
            e20: -0.787004633663861,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::translator_on_direction(a0, a1);
        check("translator_on_direction", "e01", r.e01, 0.0, 1.0);
        check("translator_on_direction", "e20", r.e20, 0.0, 1.0);
    }
}

#[test]
fn line_on_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.18410809507890302,
            e1: 0.9468965316929354,
            e2: -0.32153842424800466,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::line_on_line(a0, a1);
        check("line_on_line", "e0", r.e0, 0.0, 1.0);
        check("line_on_line", "e1", r.e1, 0.0, 1.0);
        check("line_on_line", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -1.0395075071078026,
            e1: 0.25324180314805145,
            e2: -0.9674030127812935,
        };
        let a1 = lib::Line {
            e0: -0.8978025990162488,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::line_on_line(a0, a1);
        check("line_on_line", "e0", r.e0, -0.8978025990162, 1.0);
        check("line_on_line", "e1", r.e1, 0.0, 1.0);
        check("line_on_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn line_on_point_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 2.6073148164886892,
            e1: 0.26589468033963565,
            e2: 0.9640020845242415,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::line_on_point(a0, a1);
        check("line_on_point", "e01", r.e01, 0.0, 1.0);
        check("line_on_point", "e20", r.e20, 0.0, 1.0);
        check("line_on_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.2998391734400067,
            e1: 0.9599442947485286,
            e2: -0.2801909188031438,
        };
        let a1 = lib::Point {
            e01: -0.0681883047625446,
            e20: 1.6158220893838537,
            e12: 0.0,
        };
        let r = lib::line_on_point(a0, a1);
        check(
            "line_on_point",
            "e01",
            r.e01,
            -0.8117260248187,
            1.398796457702,
        );
        check(
            "line_on_point",
            "e20",
            r.e20,
            1.398796457702,
            1.398796457702,
        );
        check("line_on_point", "e12", r.e12, 0.0, 1.398796457702);
    }
}

#[test]
fn line_on_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 1.8390314018568177,
            e1: -0.9852211353547593,
            e2: -0.1712872279251408,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::line_on_direction(a0, a1);
        check("line_on_direction", "e01", r.e01, 0.0, 1.0);
        check("line_on_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -113.08468486225794,
            e1: 0.6938264889612,
            e2: -0.7201422104110922,
        };
        let a1 = lib::Direction {
            e01: -154.33578124301474,
            e20: -1147.7708500691738,
        };
        let r = lib::line_on_direction(a0, a1);
        check(
            "line_on_direction",
            "e01",
            r.e01,
            1141.233225341,
            1141.233225341,
        );
        check(
            "line_on_direction",
            "e20",
            r.e20,
            196.9370026653,
            1141.233225341,
        );
    }
}

#[test]
fn point_on_line_matches_reference() {
    {
        let a0 = lib::Point {
            e01: -1.1724081407134233,
            e20: -0.9185778869107654,
            e12: 1.0,
        };
        let a1 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::point_on_line(a0, a1);
        check("point_on_line", "e0", r.e0, 0.0, 1.0);
        check("point_on_line", "e1", r.e1, 0.0, 1.0);
        check("point_on_line", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.8123709165032107,
            e20: -1.3617493625574304,
            e12: 1.0,
        };
        let a1 = lib::Line {
            e0: 0.7626823755767167,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::point_on_line(a0, a1);
        check("point_on_line", "e0", r.e0, 0.7626823755767, 1.0);
        check("point_on_line", "e1", r.e1, 0.0, 1.0);
        check("point_on_line", "e2", r.e2, 0.0, 1.0);
    }
}

#[test]
fn point_on_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: -1.5733697381558915,
            e20: 0.2191199164905025,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::point_on_point(a0, a1);
        check("point_on_point", "e01", r.e01, 0.0, 1.0);
        check("point_on_point", "e20", r.e20, 0.0, 1.0);
        check("point_on_point", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.9341208005703365,
            e20: 0.01452229134335732,
            e12: 1.0,
        };
        let a1 = lib::Point {
            e01: 1.3209054064016723,
            e20: -1.1879625051238107,
            e12: 0.0,
        };
        let r = lib::point_on_point(a0, a1);
        check(
            "point_on_point",
            "e01",
            r.e01,
            -1.320905406402,
            1.320905406402,
        );
        check(
            "point_on_point",
            "e20",
            r.e20,
            1.187962505124,
            1.320905406402,
        );
        check("point_on_point", "e12", r.e12, 0.0, 1.320905406402);
    }
}

#[test]
fn point_on_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.27693953353601664,
            e20: 1.9648200643345477,
            e12: 1.0,
        };
        let a1 = lib::Direction { e01: 0.0, e20: 0.0 };
        let r = lib::point_on_direction(a0, a1);
        check("point_on_direction", "e01", r.e01, 0.0, 1.0);
        check("point_on_direction", "e20", r.e20, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 1111.775432600386,
            e20: -1007.5240446013265,
            e12: 1.0,
        };
        let a1 = lib::Direction {
            e01: 1044.4327310973135,
            e20: -7.511417664790814,
        };
        let r = lib::point_on_direction(a0, a1);
        check(
            "point_on_direction",
            "e01",
            r.e01,
            -1044.432731097,
            1044.432731097,
        );
        check(
            "point_on_direction",
            "e20",
            r.e20,
            7.511417664791,
            1044.432731097,
        );
    }
}

#[test]
fn norm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -0.6819733414828248,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::norm_point(a0);
        check("norm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: 0.9231506998853489,
            e20: -0.2313713970563902,
            e12: 0.0,
        };
        let r = lib::norm_point(a0);
        check("norm_point", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -589.7172769506058,
            e01: 179.10809901701384,
            e20: 626.7348099331831,
            e12: -184.9333678474556,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 618.0346408394, 618.0346408394);
    }
}

#[test]
fn norm_rotor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 86.82310687384226,
            e12: -373.48278264584974,
        };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 383.4418349895, 383.4418349895);
    }
}

#[test]
fn norm_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::norm_translator(a0);
        check("norm_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 425.0727875560445,
            e01: 219.72738715260408,
            e20: 633.1006751815302,
        };
        let r = lib::norm_translator(a0);
        check("norm_translator", "s", r, 425.072787556, 425.072787556);
    }
}

#[test]
fn vnorm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: -1.088441572720203,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 1.08844157272, 1.08844157272);
    }
}

#[test]
fn vnorm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -1.3818856454520125,
            e20: -0.19868922477729462,
            e12: 0.0,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 1.396096466992, 1.396096466992);
    }
}

#[test]
fn vnorm_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 177.3453410747958,
            e01: 507.3791906288607,
            e20: -258.0218204312891,
            e12: 1531.8861617102218,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 569.2177991787, 569.2177991787);
    }
}

#[test]
fn vnorm_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::vnorm_translator(a0);
        check("vnorm_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -30.822333989007063,
            e01: -209.67031387874528,
            e20: -437.30411575416775,
        };
        let r = lib::vnorm_translator(a0);
        check("vnorm_translator", "s", r, 484.9706487794, 484.9706487794);
    }
}

#[test]
fn hodge_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e01", r.e01, 0.0, 1.0);
        check("hodge_line", "e20", r.e20, 0.0, 1.0);
        check("hodge_line", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e0: 1.0129296109047528,
            e1: 0.0,
            e2: 0.0,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e01", r.e01, 0.0, 1.012929610905);
        check("hodge_line", "e20", r.e20, 0.0, 1.012929610905);
        check("hodge_line", "e12", r.e12, 1.012929610905, 1.012929610905);
    }
}

#[test]
fn hodge_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 1.0);
        check("hodge_point", "e1", r.e1, 0.0, 1.0);
        check("hodge_point", "e2", r.e2, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e01: -1.8779873290182159,
            e20: 1.7906579279855321,
            e12: 0.0,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 1.877987329018);
        check("hodge_point", "e1", r.e1, 1.790657927986, 1.877987329018);
        check("hodge_point", "e2", r.e2, -1.877987329018, 1.877987329018);
    }
}

#[test]
fn hodge_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
            e12: 0.0,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "e0", r.e0, 0.0, 1.0);
        check("hodge_motor", "e1", r.e1, 0.0, 1.0);
        check("hodge_motor", "e2", r.e2, 0.0, 1.0);
        check("hodge_motor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2177.981525473804,
            e01: -125.1932827320297,
            e20: -1001.6072106492502,
            e12: -809.1431268150541,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "e0", r.e0, -809.1431268151, 2177.981525474);
        check("hodge_motor", "e1", r.e1, -1001.607210649, 2177.981525474);
        check("hodge_motor", "e2", r.e2, -125.193282732, 2177.981525474);
        check(
            "hodge_motor",
            "e012",
            r.e012,
            2177.981525474,
            2177.981525474,
        );
    }
}

#[test]
fn hodge_rotor_matches_reference() {
    {
        let a0 = lib::Rotor { s: 0.0, e12: 0.0 };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "e0", r.e0, 0.0, 1.0);
        check("hodge_rotor", "e1", r.e1, 0.0, 1.0);
        check("hodge_rotor", "e2", r.e2, 0.0, 1.0);
        check("hodge_rotor", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1264.3368156521244,
            e12: -287.3252839587219,
        };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "e0", r.e0, -287.3252839587, 1264.336815652);
        check("hodge_rotor", "e1", r.e1, 0.0, 1264.336815652);
        check("hodge_rotor", "e2", r.e2, 0.0, 1264.336815652);
        check(
            "hodge_rotor",
            "e012",
            r.e012,
            -1264.336815652,
            1264.336815652,
        );
    }
}

#[test]
fn hodge_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e20: 0.0,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "e0", r.e0, 0.0, 1.0);
        check("hodge_translator", "e1", r.e1, 0.0, 1.0);
        check("hodge_translator", "e2", r.e2, 0.0, 1.0);
        check("hodge_translator", "e012", r.e012, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -413.97734591801765,
            e01: -87.28379956881253,
            e20: -1133.1964175685691,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "e0", r.e0, 0.0, 1133.196417569);
        check(
            "hodge_translator",
            "e1",
            r.e1,
            -1133.196417569,
            1133.196417569,
        );
        check(
            "hodge_translator",
            "e2",
            r.e2,
            -87.28379956881,
            1133.196417569,
        );
        check(
            "hodge_translator",
            "e012",
            r.e012,
            -413.977345918,
            1133.196417569,
        );
    }
}

#[test]
fn normalize_line_matches_reference() {
    {
        let a0 = lib::Line {
            e0: 1770.3547102831792,
            e1: -886.9597278328436,
            e2: -914.0088990983428,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e0", r.e0, 1.390017164807, 1.390017164807);
        check(
            "normalize_line",
            "e1",
            r.e1,
            -0.6964080356433,
            1.390017164807,
        );
        check(
            "normalize_line",
            "e2",
            r.e2,
            -0.7176460463846,
            1.390017164807,
        );
    }
    {
        let a0 = lib::Line {
            e0: -0.00156191695802795,
            e1: 0.00026949628352969536,
            e2: -0.00020672459282154439,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e0", r.e0, -4.59858371561, 4.59858371561);
        check("normalize_line", "e1", r.e1, 0.7934488542988, 4.59858371561);
        check(
            "normalize_line",
            "e2",
            r.e2,
            -0.6086369325073,
            4.59858371561,
        );
    }
}

#[test]
fn normalize_point_matches_reference() {
    {
        let a0 = lib::Point {
            e01: 2457.5546251435303,
            e20: 2276.3486401381665,
            e12: -418.5256262682632,
        };
        let r = lib::normalize_point(a0);
        check(
            "normalize_point",
            "e01",
            r.e01,
            5.871933451378,
            5.871933451378,
        );
        check(
            "normalize_point",
            "e20",
            r.e20,
            5.438970751767,
            5.871933451378,
        );
        check("normalize_point", "e12", r.e12, -1.0, 5.871933451378);
    }
    {
        let a0 = lib::Point {
            e01: -0.0005836966026257817,
            e20: 0.0004966075268938962,
            e12: 0.0010723792735561931,
        };
        let r = lib::normalize_point(a0);
        check("normalize_point", "e01", r.e01, -0.5443005259605, 1.0);
        check("normalize_point", "e20", r.e20, 0.4630894489848, 1.0);
        check("normalize_point", "e12", r.e12, 1.0, 1.0);
    }
}

#[test]
fn normalize_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1424.5296331691188,
            e01: -844.8922113221552,
            e20: 243.10884669032677,
            e12: -54.70955133021331,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.9992633295817, 1.0);
        check("normalize_motor", "e01", r.e01, -0.592665666312, 1.0);
        check("normalize_motor", "e20", r.e20, 0.1705333114441, 1.0);
        check("normalize_motor", "e12", r.e12, -0.03837705243135, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.002531951852638321,
            e01: 0.0010624452869622144,
            e20: -0.0007708311312726912,
            e12: -7.943116571778947e-05,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.9995082769462, 1.0);
        check("normalize_motor", "e01", r.e01, 0.419408788131, 1.0);
        check("normalize_motor", "e20", r.e20, -0.3042917640918, 1.0);
        check("normalize_motor", "e12", r.e12, -0.03135608897921, 1.0);
    }
}

#[test]
fn normalize_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 549.2720476169679,
            e12: -345.409064616935,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, 0.8465307427727, 1.0);
        check("normalize_rotor", "e12", r.e12, -0.5323398365149, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.0007177607559610884,
            e12: 0.00018420450474498278,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, -0.9686108290465, 1.0);
        check("normalize_rotor", "e12", r.e12, 0.2485821028432, 1.0);
    }
}

#[test]
fn normalize_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: -2790.0884177583057,
            e01: -920.6215900791622,
            e20: 877.4415279291185,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, -1.0, 1.0);
        check("normalize_translator", "e01", r.e01, -0.3299614392933, 1.0);
        check("normalize_translator", "e20", r.e20, 0.314485204965, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.0010281545907170754,
            e01: -0.0007521189879311779,
            e20: -7.304977061068354e-05,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, 1.0, 1.0);
        check("normalize_translator", "e01", r.e01, -0.7315232502212, 1.0);
        check("normalize_translator", "e20", r.e20, -0.07104940372803, 1.0);
    }
}
