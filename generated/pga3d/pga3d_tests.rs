//! pga3d: every kernel on up to 2 input(s) drawn at generation time, checked
//! against the values the reference evaluator (pgagen.reference) gave for them.  Written by
//! pgagen (packages "rust"); run with `cargo test --offline`.
//! A value passes when |got - want| <= 1e-09 + 1e-09 * max(1, max |want|).

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

use pga3d as lib;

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
        let a2: f64 = -0.3693008894360808;
        let r = lib::point_from_coords(a0, a1, a2);
        check("point_from_coords", "e123", r.e123, 1.0, 1.0);
        check("point_from_coords", "e032", r.e032, 0.0, 1.0);
        check("point_from_coords", "e013", r.e013, -0.4435844416745, 1.0);
        check("point_from_coords", "e021", r.e021, -0.3693008894361, 1.0);
    }
    {
        let a0: f64 = -2.7149542131173803;
        let a1: f64 = 0.0;
        let a2: f64 = 0.027024126157381423;
        let r = lib::point_from_coords(a0, a1, a2);
        check("point_from_coords", "e123", r.e123, 1.0, 2.714954213117);
        check(
            "point_from_coords",
            "e032",
            r.e032,
            -2.714954213117,
            2.714954213117,
        );
        check("point_from_coords", "e013", r.e013, 0.0, 2.714954213117);
        check(
            "point_from_coords",
            "e021",
            r.e021,
            0.02702412615738,
            2.714954213117,
        );
    }
}

#[test]
fn direction_from_coords_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -0.4941041465525846;
        let a2: f64 = 0.9634552082230138;
        let r = lib::direction_from_coords(a0, a1, a2);
        check("direction_from_coords", "e032", r.e032, 0.0, 1.0);
        check(
            "direction_from_coords",
            "e013",
            r.e013,
            -0.4941041465526,
            1.0,
        );
        check("direction_from_coords", "e021", r.e021, 0.963455208223, 1.0);
    }
    {
        let a0: f64 = 0.7247487119635323;
        let a1: f64 = 0.0;
        let a2: f64 = -1.5601877603145236;
        let r = lib::direction_from_coords(a0, a1, a2);
        check(
            "direction_from_coords",
            "e032",
            r.e032,
            0.7247487119635,
            1.560187760315,
        );
        check("direction_from_coords", "e013", r.e013, 0.0, 1.560187760315);
        check(
            "direction_from_coords",
            "e021",
            r.e021,
            -1.560187760315,
            1.560187760315,
        );
    }
}

#[test]
fn plane_from_normal_distance_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -1.3590522766965107;
        let a2: f64 = 0.09201618988972504;
        let a3: f64 = -0.8936508825176467;
        let r = lib::plane_from_normal_distance(a0, a1, a2, a3);
        check(
            "plane_from_normal_distance",
            "e0",
            r.e0,
            0.8936508825176,
            1.359052276697,
        );
        check(
            "plane_from_normal_distance",
            "e1",
            r.e1,
            0.0,
            1.359052276697,
        );
        check(
            "plane_from_normal_distance",
            "e2",
            r.e2,
            -1.359052276697,
            1.359052276697,
        );
        check(
            "plane_from_normal_distance",
            "e3",
            r.e3,
            0.09201618988973,
            1.359052276697,
        );
    }
    {
        let a0: f64 = 0.27302260787484095;
        let a1: f64 = 0.0;
        let a2: f64 = -1.5180617619041992;
        let a3: f64 = 1.1067659808126598;
        let r = lib::plane_from_normal_distance(a0, a1, a2, a3);
        check(
            "plane_from_normal_distance",
            "e0",
            r.e0,
            -1.106765980813,
            1.518061761904,
        );
        check(
            "plane_from_normal_distance",
            "e1",
            r.e1,
            0.2730226078748,
            1.518061761904,
        );
        check(
            "plane_from_normal_distance",
            "e2",
            r.e2,
            0.0,
            1.518061761904,
        );
        check(
            "plane_from_normal_distance",
            "e3",
            r.e3,
            -1.518061761904,
            1.518061761904,
        );
    }
}

#[test]
fn rotor_from_line_angle_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.25614745972959274,
            e31: -0.054466107844784145,
            e12: -0.9651020267154747,
            e01: 0.99780623344452,
            e02: 0.8605672750375738,
            e03: 0.2162608472594265,
        };
        let a1: f64 = 0.0;
        let r = lib::rotor_from_line_angle(a0, a1);
        check("rotor_from_line_angle", "s", r.s, 1.0, 1.0);
        check("rotor_from_line_angle", "e23", r.e23, 0.0, 1.0);
        check("rotor_from_line_angle", "e31", r.e31, 0.0, 1.0);
        check("rotor_from_line_angle", "e12", r.e12, 0.0, 1.0);
        check("rotor_from_line_angle", "e01", r.e01, 0.0, 1.0);
        check("rotor_from_line_angle", "e02", r.e02, 0.0, 1.0);
        check("rotor_from_line_angle", "e03", r.e03, 0.0, 1.0);
        check("rotor_from_line_angle", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.8309286296489381,
            e31: 0.09430706658043721,
            e12: 0.5483281769367054,
            e01: 481.9425349147879,
            e02: 593.3447893056133,
            e03: -832.3782651591972,
        };
        let a1: f64 = -0.2923056498660489;
        let r = lib::rotor_from_line_angle(a0, a1);
        check(
            "rotor_from_line_angle",
            "s",
            r.s,
            0.9893386739045,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e23",
            r.e23,
            0.1210106794111,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e31",
            r.e31,
            0.01373422673495,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e12",
            r.e12,
            0.0798547105777,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e01",
            r.e01,
            70.18676635534,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e02",
            r.e02,
            86.41061761131,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e03",
            r.e03,
            -121.2217942671,
            121.2217942671,
        );
        check(
            "rotor_from_line_angle",
            "e0123",
            r.e0123,
            0.0,
            121.2217942671,
        );
    }
}

#[test]
fn translator_from_vector_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -1.151157103749474;
        let a2: f64 = -0.9642848096245376;
        let r = lib::translator_from_vector(a0, a1, a2);
        check("translator_from_vector", "s", r.s, 1.0, 1.0);
        check("translator_from_vector", "e01", r.e01, 0.0, 1.0);
        check("translator_from_vector", "e02", r.e02, 0.5755785518747, 1.0);
        check("translator_from_vector", "e03", r.e03, 0.4821424048123, 1.0);
    }
    {
        let a0: f64 = 1.325698871647581;
        let a1: f64 = 0.0;
        let a2: f64 = -0.42475264494872605;
        let r = lib::translator_from_vector(a0, a1, a2);
        check("translator_from_vector", "s", r.s, 1.0, 1.0);
        check(
            "translator_from_vector",
            "e01",
            r.e01,
            -0.6628494358238,
            1.0,
        );
        check("translator_from_vector", "e02", r.e02, 0.0, 1.0);
        check("translator_from_vector", "e03", r.e03, 0.2123763224744, 1.0);
    }
}

#[test]
fn motor_on_unit_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -0.7092812651870827,
            e013: -0.45581372906912937,
            e021: -0.1797040849098412,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check("motor_on_unit_point", "e123", r.e123, 1.0, 1.0);
        check("motor_on_unit_point", "e032", r.e032, -0.7092812651871, 1.0);
        check("motor_on_unit_point", "e013", r.e013, -0.4558137290691, 1.0);
        check("motor_on_unit_point", "e021", r.e021, -0.1797040849098, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: -0.49649736079534396,
            e02: 0.3474642363183371,
            e03: -0.053549904949660915,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -1.2199953541613122,
            e013: 0.7075175039690057,
            e021: -0.3181984702700958,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check("motor_on_unit_point", "e123", r.e123, 1.0, 1.0);
        check("motor_on_unit_point", "e032", r.e032, -0.2270006325706, 1.0);
        check("motor_on_unit_point", "e013", r.e013, 0.01258903133233, 1.0);
        check("motor_on_unit_point", "e021", r.e021, -0.2110986603708, 1.0);
    }
}

#[test]
fn join_unit_points_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 418.2677889810641,
            e013: 676.7043121943892,
            e021: 1277.4195751129676,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -1227.8964605270428,
            e013: 527.9227093272098,
            e021: -912.0921095296741,
        };
        let r = lib::join_unit_points(a0, a1);
        check(
            "join_unit_points",
            "e23",
            r.e23,
            -1646.164249508,
            1291595.466678,
        );
        check(
            "join_unit_points",
            "e31",
            r.e31,
            -148.7816028672,
            1291595.466678,
        );
        check(
            "join_unit_points",
            "e12",
            r.e12,
            -2189.511684643,
            1291595.466678,
        );
        check(
            "join_unit_points",
            "e01",
            r.e01,
            -1291595.466678,
            1291595.466678,
        );
        check(
            "join_unit_points",
            "e02",
            r.e02,
            -1187040.224889,
            1291595.466678,
        );
        check(
            "join_unit_points",
            "e03",
            r.e03,
            1051735.89415,
            1291595.466678,
        );
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -0.0022274074550561324,
            e013: 0.0009046332753723224,
            e021: -0.0006995236799642467,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -0.000570813634298259,
            e013: -0.001029860944275008,
            e021: 0.0015086242444625744,
        };
        let r = lib::join_unit_points(a0, a1);
        check("join_unit_points", "e23", r.e23, 0.001656593820758, 1.0);
        check("join_unit_points", "e31", r.e31, -0.001934494219647, 1.0);
        check("join_unit_points", "e12", r.e12, 0.002208147924427, 1.0);
        check("join_unit_points", "e01", r.e01, 6.443395739836e-07, 1.0);
        check("join_unit_points", "e02", r.e02, 3.759618543032e-06, 1.0);
        check("join_unit_points", "e03", r.e03, 2.810296952572e-06, 1.0);
    }
}

#[test]
fn gp_multivector_multivector_matches_reference() {
    {
        let a0 = lib::Multivector {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Multivector {
            e0: 0.0038603816167144594,
            e1: -0.15604224522232518,
            e2: 1.135852886139766,
            e3: 0.4725180534002772,
            s: -0.10531432005185806,
            e23: -0.9946167097424561,
            e31: 0.4093621924079928,
            e12: 1.8093911919853736,
            e01: -2.357664489422936,
            e02: 0.6703106042128567,
            e03: -0.8307791338423809,
            e0123: 0.42081722434238994,
            e123: 0.04083857876743126,
            e032: 0.04538827962958973,
            e013: 1.3651010953008238,
            e021: -1.110173204852378,
        };
        let r = lib::gp_multivector_multivector(a0, a1);
        check("gp_multivector_multivector", "e0", r.e0, 0.0, 1.0);
        check("gp_multivector_multivector", "e1", r.e1, 0.0, 1.0);
        check("gp_multivector_multivector", "e2", r.e2, 0.0, 1.0);
        check("gp_multivector_multivector", "e3", r.e3, 0.0, 1.0);
        check("gp_multivector_multivector", "s", r.s, 0.0, 1.0);
        check("gp_multivector_multivector", "e23", r.e23, 0.0, 1.0);
        check("gp_multivector_multivector", "e31", r.e31, 0.0, 1.0);
        check("gp_multivector_multivector", "e12", r.e12, 0.0, 1.0);
        check("gp_multivector_multivector", "e01", r.e01, 0.0, 1.0);
        check("gp_multivector_multivector", "e02", r.e02, 0.0, 1.0);
        check("gp_multivector_multivector", "e03", r.e03, 0.0, 1.0);
        check("gp_multivector_multivector", "e0123", r.e0123, 0.0, 1.0);
        check("gp_multivector_multivector", "e123", r.e123, 0.0, 1.0);
        check("gp_multivector_multivector", "e032", r.e032, 0.0, 1.0);
        check("gp_multivector_multivector", "e013", r.e013, 0.0, 1.0);
        check("gp_multivector_multivector", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Multivector {
            e0: 0.013219286939783146,
            e1: 0.3048947571817318,
            e2: -0.5688695276817809,
            e3: -0.14787286435121347,
            s: 1.271154107528134,
            e23: -0.5365513431943837,
            e31: 0.3671035498501592,
            e12: 0.45899279118746417,
            e01: 1.100425081512727,
            e02: -0.6511927537135148,
            e03: -0.36453305347628145,
            e0123: -1.362105997644164,
            e123: -1.378817883883951,
            e032: 1.405222713586849,
            e013: -0.8237795065667394,
            e021: -0.3554812727914011,
        };
        let a1 = lib::Multivector {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_multivector_multivector(a0, a1);
        check("gp_multivector_multivector", "e0", r.e0, 0.0, 1.0);
        check("gp_multivector_multivector", "e1", r.e1, 0.0, 1.0);
        check("gp_multivector_multivector", "e2", r.e2, 0.0, 1.0);
        check("gp_multivector_multivector", "e3", r.e3, 0.0, 1.0);
        check("gp_multivector_multivector", "s", r.s, 0.0, 1.0);
        check("gp_multivector_multivector", "e23", r.e23, 0.0, 1.0);
        check("gp_multivector_multivector", "e31", r.e31, 0.0, 1.0);
        check("gp_multivector_multivector", "e12", r.e12, 0.0, 1.0);
        check("gp_multivector_multivector", "e01", r.e01, 0.0, 1.0);
        check("gp_multivector_multivector", "e02", r.e02, 0.0, 1.0);
        check("gp_multivector_multivector", "e03", r.e03, 0.0, 1.0);
        check("gp_multivector_multivector", "e0123", r.e0123, 0.0, 1.0);
        check("gp_multivector_multivector", "e123", r.e123, 0.0, 1.0);
        check("gp_multivector_multivector", "e032", r.e032, 0.0, 1.0);
        check("gp_multivector_multivector", "e013", r.e013, 0.0, 1.0);
        check("gp_multivector_multivector", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn motor_after_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.00656562574052344,
            e23: 0.567548177606722,
            e31: -0.224588218482129,
            e12: -0.7920896986913453,
            e01: -0.4425125405105921,
            e02: 0.2024932392494404,
            e03: -0.3807575846827993,
            e0123: 0.7568781605318863,
        };
        let a2 = lib::Point {
            e123: 1.0,
            e032: -0.6884977956464451,
            e013: 0.8493589291756182,
            e021: -0.21221175221163432,
        };
        let r = lib::motor_after_motor(a0, a1, a2);
        check("motor_after_motor", "e123", r.e123, 1.0, 2.097940645749);
        check(
            "motor_after_motor",
            "e032",
            r.e032,
            -0.151800235313,
            2.097940645749,
        );
        check(
            "motor_after_motor",
            "e013",
            r.e013,
            0.7981991953651,
            2.097940645749,
        );
        check(
            "motor_after_motor",
            "e021",
            r.e021,
            2.097940645749,
            2.097940645749,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.5005922469953799,
            e02: 2.688143946175744,
            e03: 0.36637648373124027,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.23006738622233996,
            e23: 0.7121808348848375,
            e31: 0.6214654008305371,
            e12: -0.23162083626067978,
            e01: -0.11825494900700625,
            e02: 0.4936057893711556,
            e03: 0.2219735014116397,
            e0123: 0.7438095690829098,
        };
        let a2 = lib::Point {
            e123: 1.0,
            e032: 0.29866670137342594,
            e013: 0.32207298761251474,
            e021: 2.235881761668214,
        };
        let r = lib::motor_after_motor(a0, a1, a2);
        check("motor_after_motor", "e123", r.e123, 1.0, 6.443283229613);
        check(
            "motor_after_motor",
            "e032",
            r.e032,
            -2.591990497455,
            6.443283229613,
        );
        check(
            "motor_after_motor",
            "e013",
            r.e013,
            -6.443283229613,
            6.443283229613,
        );
        check(
            "motor_after_motor",
            "e021",
            r.e021,
            -1.610947750898,
            6.443283229613,
        );
    }
}

#[test]
fn plane_perp_plane_through_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.10871390734725134,
            e31: -0.7489739643583558,
            e12: 0.5067253998260504,
            e01: -0.8367528570766837,
            e02: 0.3390449271979278,
            e03: 0.38876533864991414,
        };
        let r = lib::plane_perp_plane_through_line(a0, a1);
        check("plane_perp_plane_through_line", "e0", r.e0, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e1", r.e1, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e2", r.e2, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.7835905225577399,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.143675872061269,
            e31: -0.6124598686403024,
            e12: 0.6984986328443816,
            e01: 0.6213368768059817,
            e02: -0.32107755303411145,
            e03: 0.06290064510800765,
        };
        let r = lib::plane_perp_plane_through_line(a0, a1);
        check("plane_perp_plane_through_line", "e0", r.e0, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e1", r.e1, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e2", r.e2, 0.0, 1.0);
        check("plane_perp_plane_through_line", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn meet_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.5952427335597325,
            e31: -1.9068046881949252,
            e12: -0.25163166607304593,
            e01: 0.7578973915926304,
            e02: -0.0241281566485678,
            e03: -1.000060019166843,
        };
        let r = lib::meet_plane_line(a0, a1);
        check("meet_plane_line", "e123", r.e123, 0.0, 1.0);
        check("meet_plane_line", "e032", r.e032, 0.0, 1.0);
        check("meet_plane_line", "e013", r.e013, 0.0, 1.0);
        check("meet_plane_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.47427753691879787,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.2956967265734487,
            e31: 0.46957925430221537,
            e12: -2.560769716102864,
            e01: -0.3671746536180619,
            e02: 0.48817738772427527,
            e03: -0.23061572863221338,
        };
        let r = lib::meet_plane_line(a0, a1);
        check("meet_plane_line", "e123", r.e123, 0.0, 1.21451555357);
        check(
            "meet_plane_line",
            "e032",
            r.e032,
            -0.1402423151542,
            1.21451555357,
        );
        check(
            "meet_plane_line",
            "e013",
            r.e013,
            0.2227108921186,
            1.21451555357,
        );
        check(
            "meet_plane_line",
            "e021",
            r.e021,
            -1.21451555357,
            1.21451555357,
        );
    }
}

#[test]
fn line_perp_plane_through_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.4781449054712082,
            e032: 1.332719238038727,
            e013: 0.5891513620248727,
            e021: 1.5528767472921092,
        };
        let r = lib::line_perp_plane_through_point(a0, a1);
        check("line_perp_plane_through_point", "e23", r.e23, 0.0, 1.0);
        check("line_perp_plane_through_point", "e31", r.e31, 0.0, 1.0);
        check("line_perp_plane_through_point", "e12", r.e12, 0.0, 1.0);
        check("line_perp_plane_through_point", "e01", r.e01, 0.0, 1.0);
        check("line_perp_plane_through_point", "e02", r.e02, 0.0, 1.0);
        check("line_perp_plane_through_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 1.501510124543889,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.7543491342127719,
            e032: 1.1145023034046906,
            e013: 0.3618458554226039,
            e021: -0.38961572851299003,
        };
        let r = lib::line_perp_plane_through_point(a0, a1);
        check("line_perp_plane_through_point", "e23", r.e23, 0.0, 1.0);
        check("line_perp_plane_through_point", "e31", r.e31, 0.0, 1.0);
        check("line_perp_plane_through_point", "e12", r.e12, 0.0, 1.0);
        check("line_perp_plane_through_point", "e01", r.e01, 0.0, 1.0);
        check("line_perp_plane_through_point", "e02", r.e02, 0.0, 1.0);
        check("line_perp_plane_through_point", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn distance_point_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -1.153617328970595,
            e032: -0.4453058051004362,
            e013: -0.17537263779524553,
            e021: -0.42267623765421725,
        };
        let r = lib::distance_point_plane(a0, a1);
        check("distance_point_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -3.0487635679152727,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.2385054298289599,
            e032: 0.40881877185248716,
            e013: 0.8895730553509876,
            e021: -0.0930583253200263,
        };
        let r = lib::distance_point_plane(a0, a1);
        check(
            "distance_point_plane",
            "e0123",
            r.e0123,
            0.7271466652125,
            1.0,
        );
    }
}

#[test]
fn plane_perp_line_through_point_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.7065675951222573,
            e032: 0.5872058552886891,
            e013: 0.14881978362368511,
            e021: -0.16545308629121785,
        };
        let r = lib::plane_perp_line_through_point(a0, a1);
        check("plane_perp_line_through_point", "e0", r.e0, 0.0, 1.0);
        check("plane_perp_line_through_point", "e1", r.e1, 0.0, 1.0);
        check("plane_perp_line_through_point", "e2", r.e2, 0.0, 1.0);
        check("plane_perp_line_through_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 1.5853656537930076,
            e02: -2.099054048183638,
            e03: 0.4604069896668038,
        };
        let a1 = lib::Point {
            e123: -1.286201155729923,
            e032: 1.3673167304370824,
            e013: -0.8864977147821245,
            e021: 1.1681263529686234,
        };
        let r = lib::plane_perp_line_through_point(a0, a1);
        check("plane_perp_line_through_point", "e0", r.e0, 0.0, 1.0);
        check("plane_perp_line_through_point", "e1", r.e1, 0.0, 1.0);
        check("plane_perp_line_through_point", "e2", r.e2, 0.0, 1.0);
        check("plane_perp_line_through_point", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn plane_parallel_through_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.8368104132392118,
            e032: 0.699216196416766,
            e013: 0.3817769027618182,
            e021: -0.825317376329271,
        };
        let r = lib::plane_parallel_through_point(a0, a1);
        check("plane_parallel_through_point", "e0", r.e0, 0.0, 1.0);
        check("plane_parallel_through_point", "e1", r.e1, 0.0, 1.0);
        check("plane_parallel_through_point", "e2", r.e2, 0.0, 1.0);
        check("plane_parallel_through_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.4973063527612856,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.4167641687528545,
            e032: 0.49931930204280706,
            e013: -0.3108578862238924,
            e021: 0.27274341460956575,
        };
        let r = lib::plane_parallel_through_point(a0, a1);
        check("plane_parallel_through_point", "e0", r.e0, 0.0, 1.0);
        check("plane_parallel_through_point", "e1", r.e1, 0.0, 1.0);
        check("plane_parallel_through_point", "e2", r.e2, 0.0, 1.0);
        check("plane_parallel_through_point", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn line_parallel_through_point_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.9872498992012374,
            e032: 1.0244156434893277,
            e013: 1.1794764844913035,
            e021: 1.3348521442627699,
        };
        let r = lib::line_parallel_through_point(a0, a1);
        check("line_parallel_through_point", "e23", r.e23, 0.0, 1.0);
        check("line_parallel_through_point", "e31", r.e31, 0.0, 1.0);
        check("line_parallel_through_point", "e12", r.e12, 0.0, 1.0);
        check("line_parallel_through_point", "e01", r.e01, 0.0, 1.0);
        check("line_parallel_through_point", "e02", r.e02, 0.0, 1.0);
        check("line_parallel_through_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.3282616695981666,
            e02: -0.6962904486883575,
            e03: -0.09589711171703369,
        };
        let a1 = lib::Point {
            e123: -1.397794638537416,
            e032: -2.1854864176787148,
            e013: -0.5650458997280488,
            e021: 0.28904436975683256,
        };
        let r = lib::line_parallel_through_point(a0, a1);
        check("line_parallel_through_point", "e23", r.e23, 0.0, 1.0);
        check("line_parallel_through_point", "e31", r.e31, 0.0, 1.0);
        check("line_parallel_through_point", "e12", r.e12, 0.0, 1.0);
        check("line_parallel_through_point", "e01", r.e01, 0.0, 1.0);
        check("line_parallel_through_point", "e02", r.e02, 0.0, 1.0);
        check("line_parallel_through_point", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn point_repositioned_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: -1.1690429633960104,
            e032: 0.9562006556120004,
            e013: 1.1872882901937571,
            e021: -0.5877206347130264,
        };
        let r = lib::point_repositioned(a0, a1);
        check("point_repositioned", "e123", r.e123, 0.0, 1.0);
        check("point_repositioned", "e032", r.e032, 0.0, 1.0);
        check("point_repositioned", "e013", r.e013, 0.0, 1.0);
        check("point_repositioned", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.268018950109342,
            e013: 0.5871785930250568,
            e021: -1.824904485281126,
        };
        let a1 = lib::Point {
            e123: 0.5081971903803827,
            e032: 0.6380224491619176,
            e013: 0.5713963183130266,
            e021: 1.0631373393619576,
        };
        let r = lib::point_repositioned(a0, a1);
        check("point_repositioned", "e123", r.e123, 0.0, 1.0);
        check("point_repositioned", "e032", r.e032, 0.0, 1.0);
        check("point_repositioned", "e013", r.e013, 0.0, 1.0);
        check("point_repositioned", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn plane_projected_on_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.10341554175072767,
            e31: 1.3960612716636303,
            e12: -0.827925541758439,
            e01: -0.14086916131695215,
            e02: -0.6522272571723312,
            e03: 0.24944170831785367,
        };
        let r = lib::plane_projected_on_line(a0, a1);
        check("plane_projected_on_line", "e0", r.e0, 0.0, 1.0);
        check("plane_projected_on_line", "e1", r.e1, 0.0, 1.0);
        check("plane_projected_on_line", "e2", r.e2, 0.0, 1.0);
        check("plane_projected_on_line", "e3", r.e3, 0.0, 1.0);
        check("plane_projected_on_line", "e123", r.e123, 0.0, 1.0);
        check("plane_projected_on_line", "e032", r.e032, 0.0, 1.0);
        check("plane_projected_on_line", "e013", r.e013, 0.0, 1.0);
        check("plane_projected_on_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.9827061641361274,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.29686738588997913,
            e31: -0.3014613164926452,
            e12: -0.5725446331745168,
            e01: 0.14177858044984523,
            e02: -1.0183579286552056,
            e03: 2.476297666170077,
        };
        let r = lib::plane_projected_on_line(a0, a1);
        check("plane_projected_on_line", "e0", r.e0, 0.0, 1.0);
        check("plane_projected_on_line", "e1", r.e1, 0.0, 1.0);
        check("plane_projected_on_line", "e2", r.e2, 0.0, 1.0);
        check("plane_projected_on_line", "e3", r.e3, 0.0, 1.0);
        check("plane_projected_on_line", "e123", r.e123, 0.0, 1.0);
        check("plane_projected_on_line", "e032", r.e032, 0.0, 1.0);
        check("plane_projected_on_line", "e013", r.e013, 0.0, 1.0);
        check("plane_projected_on_line", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn point_projected_on_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.6993997418221495,
            e31: 0.20528378326315852,
            e12: -0.920790744829708,
            e01: 0.0012552181205260882,
            e02: 0.5442213119894802,
            e03: -0.4959323510347937,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::point_projected_on_line(a0, a1);
        check("point_projected_on_line", "e0", r.e0, 0.0, 1.0);
        check("point_projected_on_line", "e1", r.e1, 0.0, 1.0);
        check("point_projected_on_line", "e2", r.e2, 0.0, 1.0);
        check("point_projected_on_line", "e3", r.e3, 0.0, 1.0);
        check("point_projected_on_line", "e123", r.e123, 0.0, 1.0);
        check("point_projected_on_line", "e032", r.e032, 0.0, 1.0);
        check("point_projected_on_line", "e013", r.e013, 0.0, 1.0);
        check("point_projected_on_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.711061916120784,
            e31: -2.635141020863521,
            e12: -0.9089183030115868,
            e01: -0.4374163493381032,
            e02: 0.5947677956687066,
            e03: -0.7064359727595297,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: -0.08496830654025003,
            e013: 0.6971670146028548,
            e021: -0.22543878632018882,
        };
        let r = lib::point_projected_on_line(a0, a1);
        check("point_projected_on_line", "e0", r.e0, 0.0, 1.0);
        check("point_projected_on_line", "e1", r.e1, 0.0, 1.0);
        check("point_projected_on_line", "e2", r.e2, 0.0, 1.0);
        check("point_projected_on_line", "e3", r.e3, 0.0, 1.0);
        check("point_projected_on_line", "e123", r.e123, 0.0, 1.0);
        check(
            "point_projected_on_line",
            "e032",
            r.e032,
            -0.1454347632185,
            1.0,
        );
        check(
            "point_projected_on_line",
            "e013",
            r.e013,
            0.5389700977201,
            1.0,
        );
        check(
            "point_projected_on_line",
            "e021",
            r.e021,
            0.1859026832777,
            1.0,
        );
    }
}

#[test]
fn point_projected_on_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.025341909470796637,
            e1: -0.7152449968124924,
            e2: -0.32856553027350244,
            e3: 0.06457083637764682,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::point_projected_on_plane(a0, a1);
        check("point_projected_on_plane", "e123", r.e123, 0.0, 1.0);
        check("point_projected_on_plane", "e032", r.e032, 0.0, 1.0);
        check("point_projected_on_plane", "e013", r.e013, 0.0, 1.0);
        check("point_projected_on_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 1.1478971278845598,
            e1: 0.6947830424417574,
            e2: 0.028864241472873656,
            e3: -0.3161210725891617,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.8394438375963488,
            e013: -0.28797348496597297,
            e021: -0.47928270662226624,
        };
        let r = lib::point_projected_on_plane(a0, a1);
        check("point_projected_on_plane", "e123", r.e123, 0.0, 1.0);
        check(
            "point_projected_on_plane",
            "e032",
            r.e032,
            -0.02554506457612,
            1.0,
        );
        check(
            "point_projected_on_plane",
            "e013",
            r.e013,
            -0.3239088014871,
            1.0,
        );
        check(
            "point_projected_on_plane",
            "e021",
            r.e021,
            -0.08571924460757,
            1.0,
        );
    }
}

#[test]
fn plane_reflected_in_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.7043896243763409,
            e032: 0.02946631964200051,
            e013: -0.4638161589741042,
            e021: -1.4751515695983264,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::plane_reflected_in_point(a0, a1);
        check("plane_reflected_in_point", "e0", r.e0, 0.0, 1.0);
        check("plane_reflected_in_point", "e1", r.e1, 0.0, 1.0);
        check("plane_reflected_in_point", "e2", r.e2, 0.0, 1.0);
        check("plane_reflected_in_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: -0.697318888419176,
            e032: -0.12783379668549236,
            e013: -0.4940005924083022,
            e021: 0.8145895090192199,
        };
        let a1 = lib::Plane {
            e0: -2.2774117394346853,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::plane_reflected_in_point(a0, a1);
        check(
            "plane_reflected_in_point",
            "e0",
            r.e0,
            -2.277411739435,
            2.277411739435,
        );
        check("plane_reflected_in_point", "e1", r.e1, 0.0, 2.277411739435);
        check("plane_reflected_in_point", "e2", r.e2, 0.0, 2.277411739435);
        check("plane_reflected_in_point", "e3", r.e3, 0.0, 2.277411739435);
    }
}

#[test]
fn line_reflected_in_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: -0.641253441214016,
            e032: 0.19410271427411802,
            e013: -0.5859200821233227,
            e021: 1.201033244083637,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::line_reflected_in_point(a0, a1);
        check("line_reflected_in_point", "e23", r.e23, 0.0, 1.0);
        check("line_reflected_in_point", "e31", r.e31, 0.0, 1.0);
        check("line_reflected_in_point", "e12", r.e12, 0.0, 1.0);
        check("line_reflected_in_point", "e01", r.e01, 0.0, 1.0);
        check("line_reflected_in_point", "e02", r.e02, 0.0, 1.0);
        check("line_reflected_in_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.8341609301358699,
            e032: 0.05890873526278605,
            e013: -0.8791527386578585,
            e021: 0.8740663866467822,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.5491353165839082,
            e02: -0.5464465606402072,
            e03: 1.9805534221408432,
        };
        let r = lib::line_reflected_in_point(a0, a1);
        check("line_reflected_in_point", "e23", r.e23, 0.0, 1.980553422141);
        check("line_reflected_in_point", "e31", r.e31, 0.0, 1.980553422141);
        check("line_reflected_in_point", "e12", r.e12, 0.0, 1.980553422141);
        check(
            "line_reflected_in_point",
            "e01",
            r.e01,
            -0.5491353165839,
            1.980553422141,
        );
        check(
            "line_reflected_in_point",
            "e02",
            r.e02,
            0.5464465606402,
            1.980553422141,
        );
        check(
            "line_reflected_in_point",
            "e03",
            r.e03,
            -1.980553422141,
            1.980553422141,
        );
    }
}

#[test]
fn point_reflected_in_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: -0.27193714846252764,
            e032: -0.7653178813014053,
            e013: 1.0658332522932323,
            e021: -0.3732094026913386,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::point_reflected_in_point(a0, a1);
        check("point_reflected_in_point", "e123", r.e123, 0.0, 1.0);
        check("point_reflected_in_point", "e032", r.e032, 0.0, 1.0);
        check("point_reflected_in_point", "e013", r.e013, 0.0, 1.0);
        check("point_reflected_in_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: -0.6201937291344202,
            e032: 0.23274627561624703,
            e013: 0.05383085054158037,
            e021: -0.28596507448849134,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: -0.34311995159706105,
            e013: -1.9895589675681007,
            e021: 0.29505461389283466,
        };
        let r = lib::point_reflected_in_point(a0, a1);
        check(
            "point_reflected_in_point",
            "e123",
            r.e123,
            0.0,
            1.989558967568,
        );
        check(
            "point_reflected_in_point",
            "e032",
            r.e032,
            -0.3431199515971,
            1.989558967568,
        );
        check(
            "point_reflected_in_point",
            "e013",
            r.e013,
            -1.989558967568,
            1.989558967568,
        );
        check(
            "point_reflected_in_point",
            "e021",
            r.e021,
            0.2950546138928,
            1.989558967568,
        );
    }
}

#[test]
fn line_from_points_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.289464937850522,
            e032: -0.7723715423986746,
            e013: -0.7351818789852435,
            e021: 1.2247362099458399,
        };
        let r = lib::line_from_points(a0, a1);
        check("line_from_points", "e23", r.e23, 0.0, 1.0);
        check("line_from_points", "e31", r.e31, 0.0, 1.0);
        check("line_from_points", "e12", r.e12, 0.0, 1.0);
        check("line_from_points", "e01", r.e01, 0.0, 1.0);
        check("line_from_points", "e02", r.e02, 0.0, 1.0);
        check("line_from_points", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.4383297523294237,
            e013: -0.17259994830426734,
            e021: 0.06645892057770039,
        };
        let a1 = lib::Point {
            e123: 1.054023770205313,
            e032: 1.5630444822027696,
            e013: -1.8751231783985007,
            e021: 0.12732863233486486,
        };
        let r = lib::line_from_points(a0, a1);
        check("line_from_points", "e23", r.e23, -0.4620099781434, 1.0);
        check("line_from_points", "e31", r.e31, 0.1819244482489, 1.0);
        check("line_from_points", "e12", r.e12, -0.07004928203108, 1.0);
        check("line_from_points", "e01", r.e01, 0.1026417470279, 1.0);
        check("line_from_points", "e02", r.e02, 0.04806632122634, 1.0);
        check("line_from_points", "e03", r.e03, -0.5521408815491, 1.0);
    }
}

#[test]
fn line_from_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.40255058825569767,
            e013: -0.12483916299062213,
            e021: -0.8731507269363309,
        };
        let r = lib::line_from_point_direction(a0, a1);
        check("line_from_point_direction", "e23", r.e23, 0.0, 1.0);
        check("line_from_point_direction", "e31", r.e31, 0.0, 1.0);
        check("line_from_point_direction", "e12", r.e12, 0.0, 1.0);
        check("line_from_point_direction", "e01", r.e01, 0.0, 1.0);
        check("line_from_point_direction", "e02", r.e02, 0.0, 1.0);
        check("line_from_point_direction", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.3802273019954435,
            e013: -0.3045401141536144,
            e021: -0.8652448225259014,
        };
        let a1 = lib::Direction {
            e032: 0.024379136898877996,
            e013: -0.6785835845633926,
            e021: -1.0847605125202975,
        };
        let r = lib::line_from_point_direction(a0, a1);
        check("line_from_point_direction", "e23", r.e23, 0.0, 1.0);
        check("line_from_point_direction", "e31", r.e31, 0.0, 1.0);
        check("line_from_point_direction", "e12", r.e12, 0.0, 1.0);
        check(
            "line_from_point_direction",
            "e01",
            r.e01,
            -0.2567878428823,
            1.0,
        );
        check(
            "line_from_point_direction",
            "e02",
            r.e02,
            -0.4335494849662,
            1.0,
        );
        check(
            "line_from_point_direction",
            "e03",
            r.e03,
            0.2654404306711,
            1.0,
        );
    }
}

#[test]
fn plane_from_points_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.014147595685686756,
            e032: 0.5150205491362169,
            e013: 2.2915115146247227,
            e021: 0.6144404813980167,
        };
        let a2 = lib::Point {
            e123: -1.4604623286750307,
            e032: -1.3768820190757551,
            e013: -0.7573871921419436,
            e021: 0.05962414565866555,
        };
        let r = lib::plane_from_points(a0, a1, a2);
        check("plane_from_points", "e0", r.e0, 0.0, 1.0);
        check("plane_from_points", "e1", r.e1, 0.0, 1.0);
        check("plane_from_points", "e2", r.e2, 0.0, 1.0);
        check("plane_from_points", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.06968613902555497,
            e013: -0.24182976044513405,
            e021: -0.29647378126348517,
        };
        let a1 = lib::Point {
            e123: -1.390101522534451,
            e032: -1.5205236659220764,
            e013: 0.825981398157615,
            e021: -0.5294314164357952,
        };
        let a2 = lib::Point {
            e123: 0.18946500363904584,
            e032: -0.23776210107976964,
            e013: -1.5594913652543443,
            e021: -1.6532583892436614,
        };
        let r = lib::plane_from_points(a0, a1, a2);
        check("plane_from_points", "e0", r.e0, 0.03106367349736, 1.0);
        check("plane_from_points", "e1", r.e1, -0.01628447598047, 1.0);
        check("plane_from_points", "e2", r.e2, 0.01625592340018, 1.0);
        check("plane_from_points", "e3", r.e3, -0.009432077914711, 1.0);
    }
}

#[test]
fn distance_points_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -731.2943679869139,
            e013: 621.8834818551024,
            e021: 122.55781593927748,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: 1364.4019535198174,
            e013: -369.38592108129643,
            e021: 104.00899739679143,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 2318.383523027, 2318.383523027);
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -0.0019697894204695836,
            e013: 0.0028239444425348335,
            e021: -0.0007416991798191539,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -0.0002282609862450569,
            e013: -0.00057401924763303,
            e021: 0.0007588434282687906,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 0.004102524423523, 1.0);
    }
}

#[test]
fn chirality_lines_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.551900720738905,
            e31: -1.1584041596630414,
            e12: 0.40691376853926986,
            e01: 0.7411692288930535,
            e02: -0.42506686111421493,
            e03: -0.13312253770778343,
        };
        let r = lib::chirality_lines(a0, a1);
        check("chirality_lines", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.3134919323603042,
            e02: -0.8086349724397663,
            e03: 1.2760556364693363,
        };
        let a1 = lib::Line {
            e23: 0.6408005222698562,
            e31: -0.8505259766117308,
            e12: -1.4528101990021562,
            e01: -0.1177067351435418,
            e02: -1.0645739730809407,
            e03: 0.2625585297705363,
        };
        let r = lib::chirality_lines(a0, a1);
        check("chirality_lines", "e0123", r.e0123, -0.9652157995162, 1.0);
    }
}

#[test]
fn exp_bivector_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::exp_bivector(a0);
        check("exp_bivector", "s", r.s, 1.0, 1.0);
        check("exp_bivector", "e23", r.e23, 0.0, 1.0);
        check("exp_bivector", "e31", r.e31, 0.0, 1.0);
        check("exp_bivector", "e12", r.e12, 0.0, 1.0);
        check("exp_bivector", "e01", r.e01, 0.0, 1.0);
        check("exp_bivector", "e02", r.e02, 0.0, 1.0);
        check("exp_bivector", "e03", r.e03, 0.0, 1.0);
        check("exp_bivector", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 1.0388181773848741,
            e02: -2.124527132908744,
            e03: 1.1339780829353354,
        };
        let r = lib::exp_bivector(a0);
        check("exp_bivector", "s", r.s, 1.0, 2.124527132909);
        check("exp_bivector", "e23", r.e23, 0.0, 2.124527132909);
        check("exp_bivector", "e31", r.e31, 0.0, 2.124527132909);
        check("exp_bivector", "e12", r.e12, 0.0, 2.124527132909);
        check("exp_bivector", "e01", r.e01, 1.038818177385, 2.124527132909);
        check(
            "exp_bivector",
            "e02",
            r.e02,
            -2.124527132909,
            2.124527132909,
        );
        check("exp_bivector", "e03", r.e03, 1.133978082935, 2.124527132909);
        check("exp_bivector", "e0123", r.e0123, 0.0, 2.124527132909);
    }
}

#[test]
fn log_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::log_motor(a0);
        check("log_motor", "e23", r.e23, 0.0, 1.0);
        check("log_motor", "e31", r.e31, 0.0, 1.0);
        check("log_motor", "e12", r.e12, 0.0, 1.0);
        check("log_motor", "e01", r.e01, 0.0, 1.0);
        check("log_motor", "e02", r.e02, 0.0, 1.0);
        check("log_motor", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.4282364013055317,
            e02: 0.7515565581978493,
            e03: 0.07971456222674643,
            e0123: 0.0,
        };
        let r = lib::log_motor(a0);
        check("log_motor", "e23", r.e23, 0.0, 1.0);
        check("log_motor", "e31", r.e31, 0.0, 1.0);
        check("log_motor", "e12", r.e12, 0.0, 1.0);
        check("log_motor", "e01", r.e01, 0.4282364013055, 1.0);
        check("log_motor", "e02", r.e02, 0.7515565581978, 1.0);
        check("log_motor", "e03", r.e03, 0.07971456222675, 1.0);
    }
}

#[test]
fn sqrt_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e23", r.e23, 0.0, 1.0);
        check("sqrt_motor", "e31", r.e31, 0.0, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
        check("sqrt_motor", "e01", r.e01, 0.0, 1.0);
        check("sqrt_motor", "e02", r.e02, 0.0, 1.0);
        check("sqrt_motor", "e03", r.e03, 0.0, 1.0);
        check("sqrt_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: -0.7152487570416665,
            e02: 0.2700467028295194,
            e03: 0.9638984661061456,
            e0123: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e23", r.e23, 0.0, 1.0);
        check("sqrt_motor", "e31", r.e31, 0.0, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
        check("sqrt_motor", "e01", r.e01, -0.3576243785208, 1.0);
        check("sqrt_motor", "e02", r.e02, 0.1350233514148, 1.0);
        check("sqrt_motor", "e03", r.e03, 0.4819492330531, 1.0);
        check("sqrt_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn interpolate_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1: f64 = 0.6798538076889581;
        let r = lib::interpolate_motor(a0, a1);
        check("interpolate_motor", "s", r.s, 1.0, 1.0);
        check("interpolate_motor", "e23", r.e23, 0.0, 1.0);
        check("interpolate_motor", "e31", r.e31, 0.0, 1.0);
        check("interpolate_motor", "e12", r.e12, 0.0, 1.0);
        check("interpolate_motor", "e01", r.e01, 0.0, 1.0);
        check("interpolate_motor", "e02", r.e02, 0.0, 1.0);
        check("interpolate_motor", "e03", r.e03, 0.0, 1.0);
        check("interpolate_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 1.1260471136050223,
            e02: -1.4846031140357197,
            e03: 1.6116874706234614,
            e0123: 0.0,
        };
        let a1: f64 = -1.5772840463848858;
        let r = lib::interpolate_motor(a0, a1);
        check("interpolate_motor", "s", r.s, 1.0, 2.542088935173);
        check("interpolate_motor", "e23", r.e23, 0.0, 2.542088935173);
        check("interpolate_motor", "e31", r.e31, 0.0, 2.542088935173);
        check("interpolate_motor", "e12", r.e12, 0.0, 2.542088935173);
        check(
            "interpolate_motor",
            "e01",
            r.e01,
            -1.776096147767,
            2.542088935173,
        );
        check(
            "interpolate_motor",
            "e02",
            r.e02,
            2.341640806982,
            2.542088935173,
        );
        check(
            "interpolate_motor",
            "e03",
            r.e03,
            -2.542088935173,
            2.542088935173,
        );
        check("interpolate_motor", "e0123", r.e0123, 0.0, 2.542088935173);
    }
}

#[test]
fn log_of_exp_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 2277.3342982189965,
            e31: -1990.221521133353,
            e12: -130.7675557006455,
            e01: -997.0205722897643,
            e02: -565.7194888799239,
            e03: 1902.3131389272285,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e23", r.e23, -0.9255391021261, 345.9957521523);
        check("log_of_exp", "e31", r.e31, 0.8088526314043, 345.9957521523);
        check("log_of_exp", "e12", r.e12, 0.05314568273312, 345.9957521523);
        check("log_of_exp", "e01", r.e01, -345.9957521523, 345.9957521523);
        check("log_of_exp", "e02", r.e02, 302.9586964527, 345.9957521523);
        check("log_of_exp", "e03", r.e03, 19.11767673734, 345.9957521523);
    }
    {
        let a0 = lib::Line {
            e23: 0.0020770948644599175,
            e31: -0.00021267278644697854,
            e12: 0.001389538611232749,
            e01: -0.001123763077668386,
            e02: -0.0005193386627131423,
            e03: 0.0013598290248328098,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e23", r.e23, 0.00207709486446, 1.0);
        check("log_of_exp", "e31", r.e31, -0.000212672786447, 1.0);
        check("log_of_exp", "e12", r.e12, 0.001389538611233, 1.0);
        check("log_of_exp", "e01", r.e01, -0.001123763077668, 1.0);
        check("log_of_exp", "e02", r.e02, -0.0005193386627131, 1.0);
        check("log_of_exp", "e03", r.e03, 0.001359829024833, 1.0);
    }
}

#[test]
fn exp_of_log_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::exp_of_log(a0);
        check("exp_of_log", "s", r.s, 1.0, 1.0);
        check("exp_of_log", "e23", r.e23, 0.0, 1.0);
        check("exp_of_log", "e31", r.e31, 0.0, 1.0);
        check("exp_of_log", "e12", r.e12, 0.0, 1.0);
        check("exp_of_log", "e01", r.e01, 0.0, 1.0);
        check("exp_of_log", "e02", r.e02, 0.0, 1.0);
        check("exp_of_log", "e03", r.e03, 0.0, 1.0);
        check("exp_of_log", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.7949135604615244,
            e02: -0.5275501786347881,
            e03: 0.8959220648624074,
            e0123: 0.0,
        };
        let r = lib::exp_of_log(a0);
        check("exp_of_log", "s", r.s, 1.0, 1.0);
        check("exp_of_log", "e23", r.e23, 0.0, 1.0);
        check("exp_of_log", "e31", r.e31, 0.0, 1.0);
        check("exp_of_log", "e12", r.e12, 0.0, 1.0);
        check("exp_of_log", "e01", r.e01, 0.7949135604615, 1.0);
        check("exp_of_log", "e02", r.e02, -0.5275501786348, 1.0);
        check("exp_of_log", "e03", r.e03, 0.8959220648624, 1.0);
        check("exp_of_log", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn sqrt_squared_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::sqrt_squared(a0);
        check("sqrt_squared", "s", r.s, 1.0, 1.0);
        check("sqrt_squared", "e23", r.e23, 0.0, 1.0);
        check("sqrt_squared", "e31", r.e31, 0.0, 1.0);
        check("sqrt_squared", "e12", r.e12, 0.0, 1.0);
        check("sqrt_squared", "e01", r.e01, 0.0, 1.0);
        check("sqrt_squared", "e02", r.e02, 0.0, 1.0);
        check("sqrt_squared", "e03", r.e03, 0.0, 1.0);
        check("sqrt_squared", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.7032620255313484,
            e02: -0.46284245580698363,
            e03: 0.25246749707660626,
            e0123: 0.0,
        };
        let r = lib::sqrt_squared(a0);
        check("sqrt_squared", "s", r.s, 1.0, 1.0);
        check("sqrt_squared", "e23", r.e23, 0.0, 1.0);
        check("sqrt_squared", "e31", r.e31, 0.0, 1.0);
        check("sqrt_squared", "e12", r.e12, 0.0, 1.0);
        check("sqrt_squared", "e01", r.e01, 0.7032620255313, 1.0);
        check("sqrt_squared", "e02", r.e02, -0.462842455807, 1.0);
        check("sqrt_squared", "e03", r.e03, 0.2524674970766, 1.0);
        check("sqrt_squared", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn split_euclidean_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::split_euclidean_line(a0);
        check("split_euclidean_line", "e23", r.e23, 0.0, 1.0);
        check("split_euclidean_line", "e31", r.e31, 0.0, 1.0);
        check("split_euclidean_line", "e12", r.e12, 0.0, 1.0);
        check("split_euclidean_line", "e01", r.e01, 0.0, 1.0);
        check("split_euclidean_line", "e02", r.e02, 0.0, 1.0);
        check("split_euclidean_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 1.796466414846235,
            e02: -0.6080475695253362,
            e03: 0.9495807060120998,
        };
        let r = lib::split_euclidean_line(a0);
        check("split_euclidean_line", "e23", r.e23, 0.0, 1.0);
        check("split_euclidean_line", "e31", r.e31, 0.0, 1.0);
        check("split_euclidean_line", "e12", r.e12, 0.0, 1.0);
        check("split_euclidean_line", "e01", r.e01, 0.0, 1.0);
        check("split_euclidean_line", "e02", r.e02, 0.0, 1.0);
        check("split_euclidean_line", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn split_vanishing_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::split_vanishing_line(a0);
        check("split_vanishing_line", "s", r.s, 0.0, 1.0);
        check("split_vanishing_line", "e01", r.e01, 0.0, 1.0);
        check("split_vanishing_line", "e02", r.e02, 0.0, 1.0);
        check("split_vanishing_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.4955402199745321,
            e02: 0.6523314313752988,
            e03: -0.1893800253361833,
        };
        let r = lib::split_vanishing_line(a0);
        check("split_vanishing_line", "s", r.s, 0.0, 1.0);
        check("split_vanishing_line", "e01", r.e01, -0.4955402199745, 1.0);
        check("split_vanishing_line", "e02", r.e02, 0.6523314313753, 1.0);
        check("split_vanishing_line", "e03", r.e03, -0.1893800253362, 1.0);
    }
}

#[test]
fn motor_from_points_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -246.16178946703639,
            e013: 881.6800329556133,
            e021: 521.4873303084124,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -142.73295008154983,
            e013: -318.0552579109252,
            e021: -281.17342476670916,
        };
        let a2 = lib::Point {
            e123: 1.0,
            e032: 953.0388115100791,
            e013: 433.7643001057311,
            e021: 710.3894234102248,
        };
        let a3 = lib::Point {
            e123: 1.0,
            e032: 495.83245748878306,
            e013: 53.47734176968434,
            e021: -887.2344644810976,
        };
        let a4 = lib::Point {
            e123: 1.0,
            e032: 1844.1512060747616,
            e013: 530.7024829259045,
            e021: -649.8094443958032,
        };
        let a5 = lib::Point {
            e123: 1.0,
            e032: -2.438529134001418,
            e013: 2037.1845938566762,
            e021: -2387.1484089490223,
        };
        let r = lib::motor_from_points(a0, a1, a2, a3, a4, a5);
        check(
            "motor_from_points",
            "s",
            r.s,
            0.2541581694566,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e23",
            r.e23,
            0.7452507401678,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e31",
            r.e31,
            -0.1903004184232,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e12",
            r.e12,
            -0.5863366864914,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e01",
            r.e01,
            -403.2514043341,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e02",
            r.e02,
            42.15611483821,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e03",
            r.e03,
            -193.2005028213,
            768.2821748806,
        );
        check(
            "motor_from_points",
            "e0123",
            r.e0123,
            -768.2821748806,
            768.2821748806,
        );
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 0.0007513315754723816,
            e013: -0.00012387153923162236,
            e021: -6.39573467428631e-05,
        };
        let a1 = lib::Point {
            e123: 1.0,
            e032: -0.0013063408062784331,
            e013: 0.0016497536439875114,
            e021: -0.0005108239779685318,
        };
        let a2 = lib::Point {
            e123: 1.0,
            e032: -0.0010068254049115783,
            e013: 0.0005374245157331705,
            e021: 0.0010834913439275418,
        };
        let a3 = lib::Point {
            e123: 1.0,
            e032: 0.00022309963147130907,
            e013: -0.0010515326846759628,
            e021: -0.0004128599603590836,
        };
        let a4 = lib::Point {
            e123: 1.0,
            e032: -0.0006031552738657763,
            e013: -3.578828447516932e-05,
            e021: 0.00011065414525049212,
        };
        let a5 = lib::Point {
            e123: 1.0,
            e032: -0.00026690100451231814,
            e013: 0.0005328097294505226,
            e021: -0.0015871544383572371,
        };
        let r = lib::motor_from_points(a0, a1, a2, a3, a4, a5);
        check("motor_from_points", "s", r.s, -0.7182017847583, 1.0);
        check("motor_from_points", "e23", r.e23, -0.3616466596281, 1.0);
        check("motor_from_points", "e31", r.e31, 0.5870865592602, 1.0);
        check("motor_from_points", "e12", r.e12, 0.09341981527408, 1.0);
        check("motor_from_points", "e01", r.e01, -0.0001046250690978, 1.0);
        check("motor_from_points", "e02", r.e02, -0.0002924198436464, 1.0);
        check("motor_from_points", "e03", r.e03, -5.179401328731e-05, 1.0);
        check(
            "motor_from_points",
            "e0123",
            r.e0123,
            0.0001930892448471,
            1.0,
        );
    }
}

#[test]
fn gp_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: 2.076333058384338,
            e1: 1.1145261522607026,
            e2: 0.07688186952052856,
            e3: 0.5232922901323269,
        };
        let r = lib::gp_plane_plane(a0, a1);
        check("gp_plane_plane", "s", r.s, 0.0, 1.0);
        check("gp_plane_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_plane", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.11307378716831373,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: 1.252286759419179,
            e1: 2.0494321309399193,
            e2: 0.7110922248899008,
            e3: 0.33789599975087575,
        };
        let r = lib::gp_plane_plane(a0, a1);
        check("gp_plane_plane", "s", r.s, 0.0, 1.0);
        check("gp_plane_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_plane", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_plane", "e01", r.e01, 0.2317370525898, 1.0);
        check("gp_plane_plane", "e02", r.e02, 0.08040589089424, 1.0);
        check("gp_plane_plane", "e03", r.e03, 0.03820718036086, 1.0);
        check("gp_plane_plane", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.26198090976420324,
            e31: -0.5999343714925928,
            e12: 0.5194172241173189,
            e01: -1.442971837311607,
            e02: -1.5985696248463532,
            e03: 0.03729690292307288,
        };
        let r = lib::gp_plane_line(a0, a1);
        check("gp_plane_line", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_line", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_line", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_line", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_line", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_line", "e032", r.e032, 0.0, 1.0);
        check("gp_plane_line", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.8266709270353946,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.0168853487361482,
            e31: 0.0020903854748743583,
            e12: -0.47082767750426924,
            e01: 1.8664551765711321,
            e02: -1.1731127357424445,
            e03: 1.4880992220731688,
        };
        let r = lib::gp_plane_line(a0, a1);
        check("gp_plane_line", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_line", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_line", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_line", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_line", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_line", "e032", r.e032, 0.8406295539284, 1.0);
        check("gp_plane_line", "e013", r.e013, -0.001728060898376, 1.0);
        check("gp_plane_line", "e021", r.e021, 0.3892195526364, 1.0);
    }
}

#[test]
fn gp_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -1.2364648521931265,
            e032: -0.08956555269338803,
            e013: -0.08314579410827987,
            e021: -0.5756757304771506,
        };
        let r = lib::gp_plane_point(a0, a1);
        check("gp_plane_point", "s", r.s, 0.0, 1.0);
        check("gp_plane_point", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_point", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_point", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_point", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_point", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_point", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_point", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.8018002299735265,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.22288856931775328,
            e032: -0.5724017875354811,
            e013: 0.5589765123596037,
            e021: 1.371283217618686,
        };
        let r = lib::gp_plane_point(a0, a1);
        check("gp_plane_point", "s", r.s, 0.0, 1.0);
        check("gp_plane_point", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_point", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_point", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_point", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_point", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_point", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_point", "e0123", r.e0123, 0.1787121061374, 1.0);
    }
}

#[test]
fn gp_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.10341433736188309,
            e013: 0.25746659482703493,
            e021: -2.1778696888214264,
        };
        let r = lib::gp_plane_direction(a0, a1);
        check("gp_plane_direction", "s", r.s, 0.0, 1.0);
        check("gp_plane_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_direction", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_direction", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 1.4697678809186239,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.6455059546923425,
            e013: 0.9988158540039423,
            e021: 1.8971604321270843,
        };
        let r = lib::gp_plane_direction(a0, a1);
        check("gp_plane_direction", "s", r.s, 0.0, 1.0);
        check("gp_plane_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_direction", "e31", r.e31, 0.0, 1.0);
        check("gp_plane_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_direction", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.38632219782972943,
            e23: 0.02367943869031547,
            e31: -0.19572597915689735,
            e12: 0.6017887087827004,
        };
        let r = lib::gp_plane_rotor(a0, a1);
        check("gp_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_rotor", "e032", r.e032, 0.0, 1.0);
        check("gp_plane_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 1.1710610557075662,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.2804004035172863,
            e23: 2.6168881774462394,
            e31: -0.3121671072784433,
            e12: 0.40208326057418536,
        };
        let r = lib::gp_plane_rotor(a0, a1);
        check(
            "gp_plane_rotor",
            "e0",
            r.e0,
            0.3283659925638,
            3.064535831749,
        );
        check("gp_plane_rotor", "e1", r.e1, 0.0, 3.064535831749);
        check("gp_plane_rotor", "e2", r.e2, 0.0, 3.064535831749);
        check("gp_plane_rotor", "e3", r.e3, 0.0, 3.064535831749);
        check("gp_plane_rotor", "e123", r.e123, 0.0, 3.064535831749);
        check(
            "gp_plane_rotor",
            "e032",
            r.e032,
            -3.064535831749,
            3.064535831749,
        );
        check(
            "gp_plane_rotor",
            "e013",
            r.e013,
            0.3655667422067,
            3.064535831749,
        );
        check(
            "gp_plane_rotor",
            "e021",
            r.e021,
            -0.4708640476103,
            3.064535831749,
        );
    }
}

#[test]
fn gp_plane_translator_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.6506945486149356,
            e01: -0.5946303698638926,
            e02: 0.2861074800859706,
            e03: 0.9271758143904653,
        };
        let r = lib::gp_plane_translator(a0, a1);
        check("gp_plane_translator", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_translator", "e032", r.e032, 0.0, 1.0);
        check("gp_plane_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.4512334695132609,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.48637781450618073,
            e01: -0.27585664801394616,
            e02: 0.3079768586848548,
            e03: 2.6950961618938503,
        };
        let r = lib::gp_plane_translator(a0, a1);
        check("gp_plane_translator", "e0", r.e0, -0.2194699487339, 1.0);
        check("gp_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_translator", "e032", r.e032, 0.0, 1.0);
        check("gp_plane_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_translator", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.6398643694728571,
            e23: 1.4166558165502583,
            e31: -0.5864127337474231,
            e12: 1.0481166500524943,
            e01: -1.2802965172282672,
            e02: -0.6808641643880057,
            e03: 0.3828810711600948,
            e0123: -0.18798347569585158,
        };
        let r = lib::gp_plane_motor(a0, a1);
        check("gp_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_motor", "e032", r.e032, 0.0, 1.0);
        check("gp_plane_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.9851057622628442,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.632793109033699,
            e23: 0.013541018993007962,
            e31: 0.3443002167149635,
            e12: -0.2835201446104676,
            e01: -0.4764725279406308,
            e02: -0.15184159979634135,
            e03: 0.6012192288921632,
            e0123: -0.1392205003938824,
        };
        let r = lib::gp_plane_motor(a0, a1);
        check("gp_plane_motor", "e0", r.e0, -0.6233681380293, 1.0);
        check("gp_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_motor", "e032", r.e032, 0.01333933583692, 1.0);
        check("gp_plane_motor", "e013", r.e013, 0.3391721274343, 1.0);
        check("gp_plane_motor", "e021", r.e021, -0.2792973281734, 1.0);
    }
}

#[test]
fn gp_line_plane_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: 2.8552496535710254,
            e1: -0.3471522980658016,
            e2: 0.055629567226838955,
            e3: -0.22902763228054362,
        };
        let r = lib::gp_line_plane(a0, a1);
        check("gp_line_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_line_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_line_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_line_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_line_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_line_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_line_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_line_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.08538433112790901,
            e02: 1.2405364948690278,
            e03: -0.12578665617161197,
        };
        let a1 = lib::Plane {
            e0: -0.37349388587846305,
            e1: -0.28686007081556386,
            e2: -2.193690836311785,
            e3: 0.6506071449384468,
        };
        let r = lib::gp_line_plane(a0, a1);
        check("gp_line_plane", "e0", r.e0, -2.827684593422, 2.827684593422);
        check("gp_line_plane", "e1", r.e1, 0.0, 2.827684593422);
        check("gp_line_plane", "e2", r.e2, 0.0, 2.827684593422);
        check("gp_line_plane", "e3", r.e3, 0.0, 2.827684593422);
        check("gp_line_plane", "e123", r.e123, 0.0, 2.827684593422);
        check(
            "gp_line_plane",
            "e032",
            r.e032,
            -0.5311648721447,
            2.827684593422,
        );
        check(
            "gp_line_plane",
            "e013",
            r.e013,
            0.01946848680057,
            2.827684593422,
        );
        check(
            "gp_line_plane",
            "e021",
            r.e021,
            -0.1685535620075,
            2.827684593422,
        );
    }
}

#[test]
fn gp_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.0187459938171233,
            e31: -0.07884849984009604,
            e12: -0.9330603991422325,
            e01: -1.5980118398013028,
            e02: 1.0809703446555399,
            e03: 0.45453049448348276,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 1.0);
        check("gp_line_line", "e23", r.e23, 0.0, 1.0);
        check("gp_line_line", "e31", r.e31, 0.0, 1.0);
        check("gp_line_line", "e12", r.e12, 0.0, 1.0);
        check("gp_line_line", "e01", r.e01, 0.0, 1.0);
        check("gp_line_line", "e02", r.e02, 0.0, 1.0);
        check("gp_line_line", "e03", r.e03, 0.0, 1.0);
        check("gp_line_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -1.3166963730147025,
            e02: 0.4858048508200823,
            e03: -0.4643792673297007,
        };
        let a1 = lib::Line {
            e23: 0.7687696095120209,
            e31: -1.6567657893025745,
            e12: -1.3074214650074216,
            e01: 2.5092815504368593,
            e02: -0.13036228389910223,
            e03: 2.196797402004598,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 2.078477768987);
        check("gp_line_line", "e23", r.e23, 0.0, 2.078477768987);
        check("gp_line_line", "e31", r.e31, 0.0, 2.078477768987);
        check("gp_line_line", "e12", r.e12, 0.0, 2.078477768987);
        check("gp_line_line", "e01", r.e01, 1.40451937314, 2.078477768987);
        check("gp_line_line", "e02", r.e02, 2.078477768987, 2.078477768987);
        check(
            "gp_line_line",
            "e03",
            r.e03,
            -1.807985500246,
            2.078477768987,
        );
        check(
            "gp_line_line",
            "e0123",
            r.e0123,
            -1.209961591633,
            2.078477768987,
        );
    }
}

#[test]
fn gp_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.17763756572522094,
            e032: -0.7953684135211297,
            e013: -0.3126082225987317,
            e021: 0.3975905084669906,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.0);
        check("gp_line_point", "e1", r.e1, 0.0, 1.0);
        check("gp_line_point", "e2", r.e2, 0.0, 1.0);
        check("gp_line_point", "e3", r.e3, 0.0, 1.0);
        check("gp_line_point", "e123", r.e123, 0.0, 1.0);
        check("gp_line_point", "e032", r.e032, 0.0, 1.0);
        check("gp_line_point", "e013", r.e013, 0.0, 1.0);
        check("gp_line_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -1.8886594264918362,
            e02: 1.5268669754856936,
            e03: 0.023128843889949836,
        };
        let a1 = lib::Point {
            e123: -0.172619790216911,
            e032: 0.09795704934657637,
            e013: -1.1795075541348043,
            e021: -0.4787351922058807,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.0);
        check("gp_line_point", "e1", r.e1, 0.0, 1.0);
        check("gp_line_point", "e2", r.e2, 0.0, 1.0);
        check("gp_line_point", "e3", r.e3, 0.0, 1.0);
        check("gp_line_point", "e123", r.e123, 0.0, 1.0);
        check("gp_line_point", "e032", r.e032, -0.3260199939922, 1.0);
        check("gp_line_point", "e013", r.e013, 0.2635674569975, 1.0);
        check("gp_line_point", "e021", r.e021, 0.003992496180243, 1.0);
    }
}

#[test]
fn gp_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.942170397153563,
            e013: -2.146921241500029,
            e021: 0.8140069086881003,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_line_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_line_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_line_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_line_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.4935855280120249,
            e02: 0.3767647031554728,
            e03: 0.31982968657732624,
        };
        let a1 = lib::Direction {
            e032: 1.362009396414517,
            e013: 1.8112291292352267,
            e021: -1.5472684249391053,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_line_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_line_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_line_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_line_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: 2.361103142491087,
            e23: -1.0451523288149402,
            e31: -0.7708005770156655,
            e12: -0.691074167157041,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check("gp_line_rotor", "s", r.s, 0.0, 1.0);
        check("gp_line_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_line_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_line_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_line_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_line_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_line_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_line_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.11952626097891038,
            e02: -0.16064773283816144,
            e03: 1.7413373700016146,
        };
        let a1 = lib::Rotor {
            s: 0.599437157432156,
            e23: 0.08122095154818229,
            e31: 0.7629420098009675,
            e12: 1.073404207898971,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check("gp_line_rotor", "s", r.s, 0.0, 1.756301992822);
        check("gp_line_rotor", "e23", r.e23, 0.0, 1.756301992822);
        check("gp_line_rotor", "e31", r.e31, 0.0, 1.756301992822);
        check("gp_line_rotor", "e12", r.e12, 0.0, 1.756301992822);
        check(
            "gp_line_rotor",
            "e01",
            r.e01,
            1.572627867348,
            1.756301992822,
        );
        check(
            "gp_line_rotor",
            "e02",
            r.e02,
            -0.1094313069892,
            1.756301992822,
        );
        check(
            "gp_line_rotor",
            "e03",
            r.e03,
            0.9395827557037,
            1.756301992822,
        );
        check(
            "gp_line_rotor",
            "e0123",
            r.e0123,
            1.756301992822,
            1.756301992822,
        );
    }
}

#[test]
fn gp_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.7477781355597062,
            e01: -1.245503808872554,
            e02: 0.625509055869294,
            e03: 0.11419193319187075,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "s", r.s, 0.0, 1.0);
        check("gp_line_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_line_translator", "e31", r.e31, 0.0, 1.0);
        check("gp_line_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_line_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_line_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_line_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_line_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.700319022261015,
            e02: 0.6953223868672846,
            e03: -0.34538441506313217,
        };
        let a1 = lib::Translator {
            s: 2.3358917324469397,
            e01: 0.8391909362733273,
            e02: -0.48516553212768204,
            e03: 1.320255251725985,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "s", r.s, 0.0, 1.635869414175);
        check("gp_line_translator", "e23", r.e23, 0.0, 1.635869414175);
        check("gp_line_translator", "e31", r.e31, 0.0, 1.635869414175);
        check("gp_line_translator", "e12", r.e12, 0.0, 1.635869414175);
        check(
            "gp_line_translator",
            "e01",
            r.e01,
            -1.635869414175,
            1.635869414175,
        );
        check(
            "gp_line_translator",
            "e02",
            r.e02,
            1.624197814869,
            1.635869414175,
        );
        check(
            "gp_line_translator",
            "e03",
            r.e03,
            -0.806780599662,
            1.635869414175,
        );
        check("gp_line_translator", "e0123", r.e0123, 0.0, 1.635869414175);
    }
}

#[test]
fn gp_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.2671209305455045,
            e23: -0.44300808152593424,
            e31: -0.21273972819730969,
            e12: -0.7499429104654565,
            e01: 1.7247350479702785,
            e02: -0.5825459986708662,
            e03: -0.36232116540801723,
            e0123: 0.5616893360160518,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "s", r.s, 0.0, 1.0);
        check("gp_line_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_line_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_line_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_line_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_line_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_line_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_line_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.3978363721134657,
            e02: -1.3925428254104373,
            e03: -0.06785733391307074,
        };
        let a1 = lib::Motor {
            s: 0.18891077236855155,
            e23: 0.3883793988369698,
            e31: -0.8696704309704048,
            e12: -0.10941866048593889,
            e01: 1.8544446811850406,
            e02: 0.3612150504427616,
            e03: -0.0184634559795957,
            e0123: 1.8052176912566642,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "s", r.s, 0.0, 1.372989628737);
        check("gp_line_motor", "e23", r.e23, 0.0, 1.372989628737);
        check("gp_line_motor", "e31", r.e31, 0.0, 1.372989628737);
        check("gp_line_motor", "e12", r.e12, 0.0, 1.372989628737);
        check(
            "gp_line_motor",
            "e01",
            r.e01,
            -0.01820107746477,
            1.372989628737,
        );
        check(
            "gp_line_motor",
            "e02",
            r.e02,
            -0.280242673082,
            1.372989628737,
        );
        check(
            "gp_line_motor",
            "e03",
            r.e03,
            -0.2076673975564,
            1.372989628737,
        );
        check(
            "gp_line_motor",
            "e0123",
            r.e0123,
            1.372989628737,
            1.372989628737,
        );
    }
}

#[test]
fn gp_point_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.2963053550376058,
            e1: -0.4064999899549186,
            e2: 0.2705641713610406,
            e3: -2.2920477651776863,
        };
        let r = lib::gp_point_plane(a0, a1);
        check("gp_point_plane", "s", r.s, 0.0, 1.0);
        check("gp_point_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_point_plane", "e31", r.e31, 0.0, 1.0);
        check("gp_point_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_point_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_point_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_point_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_point_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -1.2408645215115528,
            e013: 1.2822322294404336,
            e021: -1.2001941890560905,
        };
        let a1 = lib::Plane {
            e0: -0.632980531014788,
            e1: 0.7044002013679326,
            e2: 0.007541438010767163,
            e3: -0.5218488834192798,
        };
        let r = lib::gp_point_plane(a0, a1);
        check("gp_point_plane", "s", r.s, 0.0, 1.492960793477);
        check("gp_point_plane", "e23", r.e23, 0.0, 1.492960793477);
        check("gp_point_plane", "e31", r.e31, 0.0, 1.492960793477);
        check("gp_point_plane", "e12", r.e12, 0.0, 1.492960793477);
        check(
            "gp_point_plane",
            "e01",
            r.e01,
            -0.6600802671401,
            1.492960793477,
        );
        check(
            "gp_point_plane",
            "e02",
            r.e02,
            -1.492960793477,
            1.492960793477,
        );
        check(
            "gp_point_plane",
            "e03",
            r.e03,
            -0.912562543487,
            1.492960793477,
        );
        check(
            "gp_point_plane",
            "e0123",
            r.e0123,
            0.2380753465041,
            1.492960793477,
        );
    }
}

#[test]
fn gp_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Line {
            e23: 2.3273289016180874,
            e31: -0.5216979816486141,
            e12: 0.44086461826420753,
            e01: -1.02330783796552,
            e02: -1.0308260541513117,
            e03: -1.0851294795740114,
        };
        let r = lib::gp_point_line(a0, a1);
        check("gp_point_line", "e0", r.e0, 0.0, 1.0);
        check("gp_point_line", "e1", r.e1, 0.0, 1.0);
        check("gp_point_line", "e2", r.e2, 0.0, 1.0);
        check("gp_point_line", "e3", r.e3, 0.0, 1.0);
        check("gp_point_line", "e123", r.e123, 0.0, 1.0);
        check("gp_point_line", "e032", r.e032, 0.0, 1.0);
        check("gp_point_line", "e013", r.e013, 0.0, 1.0);
        check("gp_point_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.3441583814862354,
            e013: 0.94773588997808,
            e021: 0.4491609557107411,
        };
        let a1 = lib::Line {
            e23: -1.3807130349311565,
            e31: -0.6093104920725773,
            e12: 0.3863334834359435,
            e01: -1.445316807898111,
            e02: -2.48941374617676,
            e03: -0.3637221757494484,
        };
        let r = lib::gp_point_line(a0, a1);
        check(
            "gp_point_line",
            "e0",
            r.e0,
            0.07124445856462,
            1.518250609739,
        );
        check("gp_point_line", "e1", r.e1, 0.0, 1.518250609739);
        check("gp_point_line", "e2", r.e2, 0.0, 1.518250609739);
        check("gp_point_line", "e3", r.e3, 0.0, 1.518250609739);
        check("gp_point_line", "e123", r.e123, 0.0, 1.518250609739);
        check(
            "gp_point_line",
            "e032",
            r.e032,
            -0.6398205906964,
            1.518250609739,
        );
        check(
            "gp_point_line",
            "e013",
            r.e013,
            0.4872024799587,
            1.518250609739,
        );
        check(
            "gp_point_line",
            "e021",
            r.e021,
            -1.518250609739,
            1.518250609739,
        );
    }
}

#[test]
fn gp_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.2281372642751566,
            e032: 0.44966769773381265,
            e013: -0.4427522919639453,
            e021: 1.1478851973133783,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, 0.0, 1.0);
        check("gp_point_point", "e02", r.e02, 0.0, 1.0);
        check("gp_point_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 1.0707995767718,
            e013: 0.4638641781520698,
            e021: 0.023233815137325812,
        };
        let a1 = lib::Point {
            e123: -0.7638032892256396,
            e032: 0.5971613951879846,
            e013: 1.14258584524226,
            e021: 1.114731631826801,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, -0.8178802388397, 1.0);
        check("gp_point_point", "e02", r.e02, -0.3543009850265, 1.0);
        check("gp_point_point", "e03", r.e03, -0.01774606442315, 1.0);
    }
}

#[test]
fn gp_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.8262817083254606,
            e013: -1.0764958865157601,
            e021: 0.6915070546297484,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "s", r.s, 0.0, 1.0);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_point_direction", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.7545249058815762,
            e013: 1.6188240312910696,
            e021: -0.06183296826399306,
        };
        let a1 = lib::Direction {
            e032: -0.14466109059833826,
            e013: -1.697586033841972,
            e021: -0.5717358801024194,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "s", r.s, 0.0, 1.0);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_point_direction", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn gp_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.3105964550214786,
            e23: 0.15903956938640632,
            e31: -0.21038469254339598,
            e12: 0.07876496537359937,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_point_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_point_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_point_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_point_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_point_rotor", "e032", r.e032, 0.0, 1.0);
        check("gp_point_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_point_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -1.0117928902558377,
            e013: 0.7084790255788637,
            e021: 0.6946229729376037,
        };
        let a1 = lib::Rotor {
            s: -0.4344361278923764,
            e23: 0.4731427812129529,
            e31: -0.2826027168483651,
            e12: -0.18598487675129355,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "e0", r.e0, -0.8081299675762, 1.0);
        check("gp_point_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_point_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_point_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_point_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_point_rotor", "e032", r.e032, 0.3750234303875, 1.0);
        check("gp_point_rotor", "e013", r.e013, -0.4482665538835, 1.0);
        check("gp_point_rotor", "e021", r.e021, -0.2524929977888, 1.0);
    }
}

#[test]
fn gp_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.8391157162946216,
            e01: -0.8399331144352239,
            e02: -1.8788054574697302,
            e03: 0.6844604094609198,
        };
        let r = lib::gp_point_translator(a0, a1);
        check("gp_point_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_point_translator", "e032", r.e032, 0.0, 1.0);
        check("gp_point_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_point_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 1.6988896828399034,
            e013: 0.002618837193898548,
            e021: 0.5382434793872366,
        };
        let a1 = lib::Translator {
            s: 0.32713077113103495,
            e01: -0.30457759499048437,
            e02: 0.7446702359264148,
            e03: 0.005336853241507167,
        };
        let r = lib::gp_point_translator(a0, a1);
        check("gp_point_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_point_translator", "e032", r.e032, 0.555759092014, 1.0);
        check(
            "gp_point_translator",
            "e013",
            r.e013,
            0.0008567022307067,
            1.0,
        );
        check("gp_point_translator", "e021", r.e021, 0.1760760044682, 1.0);
    }
}

#[test]
fn gp_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3330612462158198,
            e23: -1.5181927651550873,
            e31: -0.7235727854359422,
            e12: -0.4169221011113215,
            e01: -0.9428734746290456,
            e02: 0.8892708633428172,
            e03: -0.23820078285517454,
            e0123: 0.5512709783588099,
        };
        let r = lib::gp_point_motor(a0, a1);
        check("gp_point_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_point_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_point_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_point_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_point_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_point_motor", "e032", r.e032, 0.0, 1.0);
        check("gp_point_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_point_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.2069490639060305,
            e013: 0.21115160277645584,
            e021: -0.818018303516467,
        };
        let a1 = lib::Motor {
            s: 0.3901315739964464,
            e23: -0.16986994934091354,
            e31: 0.3255251611019675,
            e12: 1.778712713407498,
            e01: 0.5474059907543766,
            e02: 1.3474955232114423,
            e03: -0.42124573652700087,
            e0123: -0.6849777080044211,
        };
        let r = lib::gp_point_motor(a0, a1);
        check(
            "gp_point_motor",
            "e0",
            r.e0,
            -1.351129969752,
            1.351129969752,
        );
        check("gp_point_motor", "e1", r.e1, 0.0, 1.351129969752);
        check("gp_point_motor", "e2", r.e2, 0.0, 1.351129969752);
        check("gp_point_motor", "e3", r.e3, 0.0, 1.351129969752);
        check("gp_point_motor", "e123", r.e123, 0.0, 1.351129969752);
        check(
            "gp_point_motor",
            "e032",
            r.e032,
            -0.7226009443902,
            1.351129969752,
        );
        check(
            "gp_point_motor",
            "e013",
            r.e013,
            -0.4246827516327,
            1.351129969752,
        );
        check(
            "gp_point_motor",
            "e021",
            r.e021,
            -0.2876359530078,
            1.351129969752,
        );
    }
}

#[test]
fn gp_direction_plane_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: -2.5782932876931515,
            e1: -0.8444621761603095,
            e2: 0.6989284579158949,
            e3: 0.6376124726526918,
        };
        let r = lib::gp_direction_plane(a0, a1);
        check("gp_direction_plane", "s", r.s, 0.0, 1.0);
        check("gp_direction_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_plane", "e31", r.e31, 0.0, 1.0);
        check("gp_direction_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.4077498453498936,
            e013: -1.901689850268594,
            e021: 2.025286413384844,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::gp_direction_plane(a0, a1);
        check("gp_direction_plane", "s", r.s, 0.0, 1.0);
        check("gp_direction_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_plane", "e31", r.e31, 0.0, 1.0);
        check("gp_direction_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_plane", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_line_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.6128122680303174,
            e31: -0.9923940840510646,
            e12: -0.7999646600412825,
            e01: -0.7904550461270065,
            e02: 0.54282499368572,
            e03: 0.3747552227944239,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_line", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_line", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_line", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -0.5793141738677782,
            e013: -0.8507100176385621,
            e021: 0.14460055779299383,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_line", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_line", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_line", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_line", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_point_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: 1.2498086873978265,
            e032: 0.2202605075142211,
            e013: 0.41467065852083496,
            e021: 0.9238391191749289,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "s", r.s, 0.0, 1.0);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -1.0781615064002779,
            e013: -0.18753185856076826,
            e021: -0.19790237551410317,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "s", r.s, 0.0, 1.0);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_point", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.32735486519043266,
            e23: -0.9072521391959435,
            e31: -0.011065558494895702,
            e12: -1.0863694959342336,
        };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_rotor", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 1.3915992507341641,
            e013: -0.2589927608127258,
            e021: -0.9235780606572359,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_rotor", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_rotor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.1194405705746766,
            e01: -0.33689769018927695,
            e02: -2.2648617177787886,
            e03: -0.20253905690262103,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 1.406782476395419,
            e013: 0.41907384752832855,
            e021: -0.3737522268704439,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_translator", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.176906655454595,
            e23: -0.7236026158638014,
            e31: -0.3622967180710862,
            e12: -1.2970711359757492,
            e01: 0.7282875312596572,
            e02: -0.3380649179680475,
            e03: 1.3896691135312975,
            e0123: -0.9735266776277669,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -0.33068419807763094,
            e013: -2.2786490622652584,
            e021: -0.6516095246864303,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("gp_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.8999584122985119,
            e1: 1.6481627896353448,
            e2: 0.8285360654483969,
            e3: 0.5200862742614316,
        };
        let r = lib::gp_rotor_plane(a0, a1);
        check("gp_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.5647169784307673,
            e23: 1.8521554847374417,
            e31: -0.19140976349732008,
            e12: -0.5918492257447576,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::gp_rotor_plane(a0, a1);
        check("gp_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.013919402842573406,
            e31: -0.5273016983079083,
            e12: -0.19300637400462364,
            e01: 1.9158893686749483,
            e02: -0.920260435968408,
            e03: 1.7326752913992531,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "s", r.s, 0.0, 1.0);
        check("gp_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1972271248522095,
            e23: 0.47391447077236587,
            e31: 1.055263537228982,
            e12: 0.025311724596118922,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "s", r.s, 0.0, 1.0);
        check("gp_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.9332765568315,
            e032: 0.10779116265992311,
            e013: -1.0259340812739937,
            e021: 0.987763163464647,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.8822785520314871,
            e23: -0.7361065634977514,
            e31: -2.8235819889662293,
            e12: 2.0655581416536886,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.9593924442080483,
            e013: -0.3327329868266849,
            e021: -0.6026402335586507,
        };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.13164506634304052,
            e23: -1.3536957983958917,
            e31: -0.6076320993725646,
            e12: 0.5541713498885081,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.46485346398507904,
            e23: 2.422692653558481,
            e31: 1.7617995901637185,
            e12: -0.3309395740553604,
        };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.4895238388392673,
            e23: 1.0827126570318226,
            e31: 0.3818276403698387,
            e12: -0.32760421419691527,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.9352373373835082,
            e01: -1.6855079252091567,
            e02: 0.9018683027196988,
            e03: -2.442583647068003,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_translator", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.04171831859315828,
            e23: -0.2240258531496456,
            e31: 0.5127075957264252,
            e12: 0.03176249871914957,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_translator", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.06860140027120394,
            e23: -0.6247026880043828,
            e31: 1.1170340074712362,
            e12: -1.423173033913466,
            e01: 0.2234818982070624,
            e02: -0.3355231179448563,
            e03: -0.3919595524943436,
            e0123: 0.8717482457119369,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 1.053664460892156,
            e23: 0.8315810053722522,
            e31: -1.0869316968343847,
            e12: -0.03013123403915896,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_plane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: 2.315345213667209,
            e1: 0.5130825532237319,
            e2: 1.602572314059985,
            e3: -0.13472989187528472,
        };
        let r = lib::gp_translator_plane(a0, a1);
        check("gp_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.34038890533684973,
            e01: 0.25872617368390477,
            e02: -0.44520667238456635,
            e03: -1.0848317010614705,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::gp_translator_plane(a0, a1);
        check("gp_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.7619409255185338,
            e31: 0.5334144361611429,
            e12: -1.478011054244182,
            e01: 1.5676980117263553,
            e02: -1.956525329824883,
            e03: -0.7603199214889126,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "s", r.s, 0.0, 1.0);
        check("gp_translator_line", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_line", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_line", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_line", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_line", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_line", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.0378451881512976,
            e01: 0.36007973805982235,
            e02: 0.05977293491823929,
            e03: 0.36362174823762716,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "s", r.s, 0.0, 1.0);
        check("gp_translator_line", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_line", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_line", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_line", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_line", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_line", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.68339667646353,
            e032: -0.977125354539463,
            e013: 0.2869762620458229,
            e021: -1.1804161892106815,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_point", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_point", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.6353804175490939,
            e01: -1.717767190808569,
            e02: 0.6330865847985871,
            e03: -1.1549699294878488,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_point", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_point", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.7293175133771859,
            e013: -0.3991684055620346,
            e021: 0.9237399306469051,
        };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.183846593199964,
            e01: 0.19798564603184954,
            e02: 1.7544953386965003,
            e03: 0.7137747065512831,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: 2.029447367094643,
            e23: 0.14833905419428248,
            e31: 0.7903098157334991,
            e12: -0.6237069664474194,
        };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.5115234069863686,
            e01: 1.691849640824414,
            e02: 0.6937028265105131,
            e03: -0.32758640949342205,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.2786062907444326,
            e01: -1.8021471730036913,
            e02: -1.0108002693546008,
            e03: 0.6696689475949218,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.3418835064382548,
            e01: 0.8733774599516081,
            e02: -0.32618548754170634,
            e03: 2.1694677741048105,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.09227967293576635,
            e23: -1.0415145101009238,
            e31: -0.8434613427501829,
            e12: -0.0332430874033484,
            e01: 0.027525457740122106,
            e02: 1.3791008978783712,
            e03: 0.6358348963879569,
            e0123: 1.0541714222182577,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3983146621626861,
            e01: 0.21768880951247668,
            e02: 0.21082391589488544,
            e03: 1.016056869732132,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.69653204863452,
            e1: -0.5844420262808809,
            e2: -0.05208617521582547,
            e3: 0.4627781981807361,
        };
        let r = lib::gp_motor_plane(a0, a1);
        check("gp_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.36282530519649014,
            e23: 0.024778229322643737,
            e31: -1.2543828280395002,
            e12: 0.9164190270691116,
            e01: 0.2945370405154626,
            e02: -0.2856222677304204,
            e03: -0.9830323148174823,
            e0123: 2.6365121134783003,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::gp_motor_plane(a0, a1);
        check("gp_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_plane", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.734026231811901,
            e31: 1.2384065765395003,
            e12: -1.5275352705495588,
            e01: -0.9692754263624014,
            e02: 0.08238584767548297,
            e03: 1.4439437574805243,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "s", r.s, 0.0, 1.0);
        check("gp_motor_line", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_line", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_line", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_line", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_line", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_line", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6978553224923449,
            e23: 0.1946274885174101,
            e31: -0.8963555413813049,
            e12: -0.9807743926948755,
            e01: 0.40784137826233097,
            e02: -1.024324176928646,
            e03: 1.2160493464863888,
            e0123: 0.5411997964754112,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "s", r.s, 0.0, 1.0);
        check("gp_motor_line", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_line", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_line", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_line", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_line", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_line", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.6659150239091985,
            e032: -0.23541570924832134,
            e013: -0.6805797982993872,
            e021: -0.22088798297172008,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_point", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_point", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_point", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_point", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_point", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_point", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.2098908595156743,
            e23: -0.5500213523635825,
            e31: -0.5044508614165576,
            e12: -0.0362436782651349,
            e01: -1.4041768086001416,
            e02: 0.4536733256890533,
            e03: -1.788851981429504,
            e0123: -1.0333390850704371,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_point", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_point", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_point", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_point", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_point", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_point", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.5832346654731881,
            e013: 0.04423485777669827,
            e021: -1.6207500576500828,
        };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.12682376336986198,
            e23: 0.8815805568240006,
            e31: -0.04183349018883712,
            e12: -0.5558050584577089,
            e01: 0.5389610232864117,
            e02: 0.4186467537396977,
            e03: 0.5999690004180049,
            e0123: 0.6766176194534613,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("gp_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.4782905140644,
            e23: -0.23720505127294167,
            e31: 1.2377200811953815,
            e12: -0.7279935882810017,
        };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.00303419235292561,
            e23: 0.03446923832555428,
            e31: 1.4864044379930674,
            e12: -1.2671959630885363,
            e01: 1.3433775736878486,
            e02: 0.09836534940718868,
            e03: 0.30911504729408656,
            e0123: -0.2937136856113812,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.0851743921777977,
            e01: -1.1130553377527903,
            e02: -0.44173363748490785,
            e03: 0.41857640359430565,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_translator", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6674809806087436,
            e23: -0.08125282892358746,
            e31: 1.6709912565159806,
            e12: -0.5109060498912029,
            e01: 1.0037001521590379,
            e02: -0.10594470318701578,
            e03: 0.14524804376561248,
            e0123: 1.6709628196403847,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_translator", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.7478140438560503,
            e23: 0.2005560435706275,
            e31: 0.26236332444885263,
            e12: -2.1592759277108646,
            e01: 0.825644665292641,
            e02: 1.644009795320078,
            e03: -0.24357460640392742,
            e0123: 0.4312661320274837,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.0319731497029578,
            e23: -1.8980610120899108,
            e31: 0.6683716222079061,
            e12: 1.4734652692363153,
            e01: 0.3006691865178324,
            e02: 0.012904339105756809,
            e03: -0.3783289565857901,
            e0123: 1.969872130044398,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.6693861029071781,
            e1: 0.1390061422417661,
            e2: -0.8846865112846256,
            e3: -0.06659092564561706,
        };
        let r = lib::wedge_plane_plane(a0, a1);
        check("wedge_plane_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_plane", "e31", r.e31, 0.0, 1.0);
        check("wedge_plane_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_plane_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_plane_plane", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.18630067308717213,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.581745944408628,
            e1: 0.3164891463111179,
            e2: 0.5772439028726664,
            e3: 0.975821979055767,
        };
        let r = lib::wedge_plane_plane(a0, a1);
        check("wedge_plane_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_plane", "e31", r.e31, 0.0, 1.0);
        check("wedge_plane_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_plane", "e01", r.e01, 0.05896214098255, 1.0);
        check("wedge_plane_plane", "e02", r.e02, 0.1075409276406, 1.0);
        check("wedge_plane_plane", "e03", r.e03, 0.1817962915113, 1.0);
    }
}

#[test]
fn wedge_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.169579968028064,
            e31: -1.3698596585475518,
            e12: 1.946953995352904,
            e01: 1.02808955780473,
            e02: -0.20763874390696974,
            e03: -0.3229171525661833,
        };
        let r = lib::wedge_plane_line(a0, a1);
        check("wedge_plane_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_line", "e032", r.e032, 0.0, 1.0);
        check("wedge_plane_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_line", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.3847332629807265,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.4025092517725533,
            e31: -1.2330807035256546,
            e12: -0.9282297540933377,
            e01: -0.8093477943693387,
            e02: -0.41043796620983336,
            e03: 0.07911746008861471,
        };
        let r = lib::wedge_plane_line(a0, a1);
        check("wedge_plane_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_line", "e032", r.e032, -0.1548586978144, 1.0);
        check("wedge_plane_line", "e013", r.e013, 0.474407162586, 1.0);
        check("wedge_plane_line", "e021", r.e021, 0.3571208620881, 1.0);
    }
}

#[test]
fn wedge_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.0911158684696104,
            e032: -1.7591341832582776,
            e013: 0.45025074186981423,
            e021: -1.7096658624242065,
        };
        let r = lib::wedge_plane_point(a0, a1);
        check("wedge_plane_point", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.32965981058640065,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: 2.168868591036883,
            e032: 0.6905917399081688,
            e013: -1.0410454198664507,
            e021: 0.3975453308870928,
        };
        let r = lib::wedge_plane_point(a0, a1);
        check("wedge_plane_point", "e0123", r.e0123, -0.714988808908, 1.0);
    }
}

#[test]
fn wedge_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.9435221468786146,
            e013: 0.1537670044849847,
            e021: -0.43852289162852653,
        };
        let r = lib::wedge_plane_direction(a0, a1);
        check("wedge_plane_direction", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.4638026204053391,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.9333487928052656,
            e013: -1.432103950112195,
            e021: -0.44699942808380405,
        };
        let r = lib::wedge_plane_direction(a0, a1);
        check("wedge_plane_direction", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 2.288067537495608,
            e23: -1.6320667667477893,
            e31: 0.7856746260056422,
            e12: -0.05197766826546984,
        };
        let r = lib::wedge_plane_rotor(a0, a1);
        check("wedge_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("wedge_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_plane_rotor", "e3", r.e3, 0.0, 1.0);
        check("wedge_plane_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_rotor", "e032", r.e032, 0.0, 1.0);
        check("wedge_plane_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.1511786268148456,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.1104184072850798,
            e23: -0.09670054126398824,
            e31: 1.1410210430614274,
            e12: 0.9830298755637252,
        };
        let r = lib::wedge_plane_rotor(a0, a1);
        check("wedge_plane_rotor", "e0", r.e0, 0.1678715300033, 1.0);
        check("wedge_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_plane_rotor", "e3", r.e3, 0.0, 1.0);
        check("wedge_plane_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_rotor", "e032", r.e032, 0.01461905504054, 1.0);
        check("wedge_plane_rotor", "e013", r.e013, -0.1724979944569, 1.0);
        check("wedge_plane_rotor", "e021", r.e021, -0.1486131067057, 1.0);
    }
}

#[test]
fn wedge_plane_translator_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.8871691656962463,
            e01: 0.3272542545706931,
            e02: -0.38210764578728285,
            e03: 0.07605783907548011,
        };
        let r = lib::wedge_plane_translator(a0, a1);
        check("wedge_plane_translator", "e0", r.e0, 0.0, 1.0);
        check("wedge_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_plane_translator", "e3", r.e3, 0.0, 1.0);
        check("wedge_plane_translator", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_translator", "e032", r.e032, 0.0, 1.0);
        check("wedge_plane_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.35852769877499086,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.23404837876636386,
            e01: -1.6748667539189892,
            e02: 0.6797434163328271,
            e03: -0.5053416394196569,
        };
        let r = lib::wedge_plane_translator(a0, a1);
        check("wedge_plane_translator", "e0", r.e0, 0.08391282664112, 1.0);
        check("wedge_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_plane_translator", "e3", r.e3, 0.0, 1.0);
        check("wedge_plane_translator", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_translator", "e032", r.e032, 0.0, 1.0);
        check("wedge_plane_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_translator", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.6768480873875417,
            e23: 0.44219358471738035,
            e31: -0.6731789463852822,
            e12: 0.4895459311945081,
            e01: -0.8893484573849978,
            e02: 1.1519924351136723,
            e03: 1.6923810592714201,
            e0123: -0.6566938174161222,
        };
        let r = lib::wedge_plane_motor(a0, a1);
        check("wedge_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("wedge_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("wedge_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("wedge_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("wedge_plane_motor", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_motor", "e032", r.e032, 0.0, 1.0);
        check("wedge_plane_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.802546982382513,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.8380858924527808,
            e23: 0.49995162202676674,
            e31: -0.46696405812951836,
            e12: 0.7254377394497746,
            e01: 0.029624131028864548,
            e02: 1.7369510466583866,
            e03: -0.5319613547833336,
            e0123: 0.07984531001930495,
        };
        let r = lib::wedge_plane_motor(a0, a1);
        check(
            "wedge_plane_motor",
            "e0",
            r.e0,
            -1.475150286348,
            1.475150286348,
        );
        check("wedge_plane_motor", "e1", r.e1, 0.0, 1.475150286348);
        check("wedge_plane_motor", "e2", r.e2, 0.0, 1.475150286348);
        check("wedge_plane_motor", "e3", r.e3, 0.0, 1.475150286348);
        check("wedge_plane_motor", "e123", r.e123, 0.0, 1.475150286348);
        check(
            "wedge_plane_motor",
            "e032",
            r.e032,
            -0.4012346655948,
            1.475150286348,
        );
        check(
            "wedge_plane_motor",
            "e013",
            r.e013,
            0.3747605957329,
            1.475150286348,
        );
        check(
            "wedge_plane_motor",
            "e021",
            r.e021,
            -0.5821978687018,
            1.475150286348,
        );
    }
}

#[test]
fn wedge_line_plane_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.15988854970833877,
            e1: 0.5738170884591238,
            e2: 1.3568260335766906,
            e3: 0.606565172726322,
        };
        let r = lib::wedge_line_plane(a0, a1);
        check("wedge_line_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_line_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_line_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_line_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.06745072571067487,
            e02: -0.7669292731426212,
            e03: -0.16556641376911643,
        };
        let a1 = lib::Plane {
            e0: 1.1348766228254408,
            e1: 0.2299852189128975,
            e2: 1.6354764772969501,
            e3: 0.7266011636021769,
        };
        let r = lib::wedge_line_plane(a0, a1);
        check("wedge_line_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_line_plane", "e032", r.e032, 0.2864717271162, 1.0);
        check("wedge_line_plane", "e013", r.e013, -0.01093194787187, 1.0);
        check("wedge_line_plane", "e021", r.e021, -0.066068321498, 1.0);
    }
}

#[test]
fn wedge_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.03783875735879665,
            e31: 0.6698689340848136,
            e12: -0.4697264913251521,
            e01: 0.1744899649517245,
            e02: -0.5369239361552122,
            e03: -0.8073287553283449,
        };
        let r = lib::wedge_line_line(a0, a1);
        check("wedge_line_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.561728318307212,
            e02: 1.876893648644292,
            e03: -0.501239113261735,
        };
        let a1 = lib::Line {
            e23: -0.841882489035582,
            e31: 0.9912418308388392,
            e12: -0.017114409391934836,
            e01: -0.48957994060831544,
            e02: 1.5610006500793039,
            e03: -0.057180708568439084,
        };
        let r = lib::wedge_line_line(a0, a1);
        check(
            "wedge_line_line",
            "e0123",
            r.e0123,
            1.396124673181,
            1.396124673181,
        );
    }
}

#[test]
fn wedge_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.06571421474660505,
            e23: -1.7741224521557752,
            e31: -1.0152903993336455,
            e12: 1.986645845408029,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_line_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_line_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_line_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_line_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_line_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_line_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_line_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -1.23222976402809,
            e02: 0.437081172367019,
            e03: 0.48773769298773856,
        };
        let a1 = lib::Rotor {
            s: 1.3314536526395067,
            e23: 0.5586893020791277,
            e31: 0.346155479201386,
            e12: 1.829255015339658,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "s", r.s, 0.0, 1.640656820206);
        check("wedge_line_rotor", "e23", r.e23, 0.0, 1.640656820206);
        check("wedge_line_rotor", "e31", r.e31, 0.0, 1.640656820206);
        check("wedge_line_rotor", "e12", r.e12, 0.0, 1.640656820206);
        check(
            "wedge_line_rotor",
            "e01",
            r.e01,
            -1.640656820206,
            1.640656820206,
        );
        check(
            "wedge_line_rotor",
            "e02",
            r.e02,
            0.581953323448,
            1.640656820206,
        );
        check(
            "wedge_line_rotor",
            "e03",
            r.e03,
            0.6494001328585,
            1.640656820206,
        );
        check(
            "wedge_line_rotor",
            "e0123",
            r.e0123,
            0.3550610768726,
            1.640656820206,
        );
    }
}

#[test]
fn wedge_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.30024721234923435,
            e01: -0.5010873359215948,
            e02: 0.7494836429238572,
            e03: -1.2263376828405597,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "s", r.s, 0.0, 1.0);
        check("wedge_line_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_line_translator", "e31", r.e31, 0.0, 1.0);
        check("wedge_line_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_line_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_line_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_line_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_line_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.33481134387807154,
            e02: 0.18948941488454385,
            e03: -1.6030844021543507,
        };
        let a1 = lib::Translator {
            s: -2.724020169615701,
            e01: 1.0551775701790462,
            e02: 1.4312541425819671,
            e03: 0.45171381108714126,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "s", r.s, 0.0, 4.366834245065);
        check("wedge_line_translator", "e23", r.e23, 0.0, 4.366834245065);
        check("wedge_line_translator", "e31", r.e31, 0.0, 4.366834245065);
        check("wedge_line_translator", "e12", r.e12, 0.0, 4.366834245065);
        check(
            "wedge_line_translator",
            "e01",
            r.e01,
            0.91203285374,
            4.366834245065,
        );
        check(
            "wedge_line_translator",
            "e02",
            r.e02,
            -0.5161729880742,
            4.366834245065,
        );
        check(
            "wedge_line_translator",
            "e03",
            r.e03,
            4.366834245065,
            4.366834245065,
        );
        check(
            "wedge_line_translator",
            "e0123",
            r.e0123,
            0.0,
            4.366834245065,
        );
    }
}

#[test]
fn wedge_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.13763488012182643,
            e23: -2.007837228240007,
            e31: 0.7604134682416512,
            e12: 1.5196603712079426,
            e01: 0.2349713888180516,
            e02: 2.193900929498253,
            e03: -0.7764396766472234,
            e0123: 0.5585497048665284,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "s", r.s, 0.0, 1.0);
        check("wedge_line_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_line_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_line_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_line_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_line_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_line_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_line_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.8196138111075209,
            e02: -1.838000889563725,
            e03: -0.6863843583939283,
        };
        let a1 = lib::Motor {
            s: -0.4103999520830869,
            e23: 1.5882969838194816,
            e31: 0.5082796023653854,
            e12: -0.28122673066537085,
            e01: -1.0982679643323496,
            e02: 1.2612551169951995,
            e03: 0.4725299037139327,
            e0123: 1.5252926347656175,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "s", r.s, 0.0, 2.042978876283);
        check("wedge_line_motor", "e23", r.e23, 0.0, 2.042978876283);
        check("wedge_line_motor", "e31", r.e31, 0.0, 2.042978876283);
        check("wedge_line_motor", "e12", r.e12, 0.0, 2.042978876283);
        check(
            "wedge_line_motor",
            "e01",
            r.e01,
            0.3363694688052,
            2.042978876283,
        );
        check(
            "wedge_line_motor",
            "e02",
            r.e02,
            0.7543154770056,
            2.042978876283,
        );
        check(
            "wedge_line_motor",
            "e03",
            r.e03,
            0.2816921077954,
            2.042978876283,
        );
        check(
            "wedge_line_motor",
            "e0123",
            r.e0123,
            -2.042978876283,
            2.042978876283,
        );
    }
}

#[test]
fn wedge_point_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.627090463538217,
            e1: 1.4769979554074584,
            e2: -1.045589688067699,
            e3: 1.0230743458334406,
        };
        let r = lib::wedge_point_plane(a0, a1);
        check("wedge_point_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.01374215192021413,
            e013: 0.08000476501440383,
            e021: -0.12963180042257413,
        };
        let a1 = lib::Plane {
            e0: 0.005787080800452517,
            e1: -0.7754860144458289,
            e2: -0.056351235066894295,
            e3: -0.22068103954030868,
        };
        let r = lib::wedge_point_plane(a0, a1);
        check(
            "wedge_point_plane",
            "e0123",
            r.e0123,
            -0.01344206653242,
            1.0,
        );
    }
}

#[test]
fn wedge_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.3647167335825633,
            e23: -1.0412006436681585,
            e31: 1.5936645772488283,
            e12: 0.25106245224987805,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check("wedge_point_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_point_rotor", "e032", r.e032, 0.0, 1.0);
        check("wedge_point_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_point_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 1.052490277758671,
            e013: -0.5731361337998948,
            e021: 0.20268967216680253,
        };
        let a1 = lib::Rotor {
            s: 0.5182563014897212,
            e23: 0.48442916703604966,
            e31: -0.9771947666285448,
            e12: 1.1519311386300746,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check("wedge_point_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_point_rotor", "e032", r.e032, 0.5454597187051, 1.0);
        check("wedge_point_rotor", "e013", r.e013, -0.2970314129533, 1.0);
        check("wedge_point_rotor", "e021", r.e021, 0.1050451998473, 1.0);
    }
}

#[test]
fn wedge_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.13135156450810848,
            e01: -0.5104658049412645,
            e02: -0.5329521318494547,
            e03: -1.2151063483743838,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check("wedge_point_translator", "e123", r.e123, 0.0, 1.0);
        check("wedge_point_translator", "e032", r.e032, 0.0, 1.0);
        check("wedge_point_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_point_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.6589703992923327,
            e013: -1.0228650535997097,
            e021: 0.5964246823068169,
        };
        let a1 = lib::Translator {
            s: -0.2681206037328987,
            e01: -0.07363385195970534,
            e02: 0.42544105913167535,
            e03: 0.027639530581300323,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check("wedge_point_translator", "e123", r.e123, 0.0, 1.0);
        check(
            "wedge_point_translator",
            "e032",
            r.e032,
            0.1766835413004,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e013",
            r.e013,
            0.2742511957084,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e021",
            r.e021,
            -0.1599137459013,
            1.0,
        );
    }
}

#[test]
fn wedge_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.47931455310472565,
            e23: -0.27619844086160766,
            e31: 0.158231288340648,
            e12: -0.09842108969085857,
            e01: 1.5399182855743159,
            e02: 0.6255845268534649,
            e03: -1.4531338664880922,
            e0123: -0.16271489073609322,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e123", r.e123, 0.0, 1.0);
        check("wedge_point_motor", "e032", r.e032, 0.0, 1.0);
        check("wedge_point_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_point_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.5651789603083673,
            e013: -0.8166371723749162,
            e021: -0.6795874129172051,
        };
        let a1 = lib::Motor {
            s: 0.1640222415100402,
            e23: -1.6469912086548417,
            e31: 0.11755526799036785,
            e12: -0.3054668925826855,
            e01: -0.9410749176705048,
            e02: -1.4422995871923774,
            e03: 0.14011147760476853,
            e0123: 1.3398847458174705,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e123", r.e123, 0.0, 1.0);
        check("wedge_point_motor", "e032", r.e032, -0.09270191992409, 1.0);
        check("wedge_point_motor", "e013", r.e013, -0.1339466595134, 1.0);
        check("wedge_point_motor", "e021", r.e021, -0.1114674507687, 1.0);
    }
}

#[test]
fn wedge_direction_plane_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.290028259987277,
            e1: 0.4549268211932445,
            e2: -1.5557521108745906,
            e3: 1.2567753040562615,
        };
        let r = lib::wedge_direction_plane(a0, a1);
        check("wedge_direction_plane", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.14248303297565929,
            e013: 1.7712597216334085,
            e021: 0.03620748775138743,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::wedge_direction_plane(a0, a1);
        check("wedge_direction_plane", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.07477213648556837,
            e23: -0.3357260475065235,
            e31: 0.44893275268613236,
            e12: 0.5680974928459864,
        };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_rotor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.4674865628619137,
            e013: -0.0175562080865086,
            e021: 0.386287780932477,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_rotor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.2895748031921118,
            e01: -0.44211939221359126,
            e02: 0.49045675432322855,
            e03: -0.6691593433784233,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_translator", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.3452609914646468,
            e013: -1.3139827262205852,
            e021: -0.3645175885919827,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_translator", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.2168841771864096,
            e23: -0.1080675668214745,
            e31: 0.4489204317503866,
            e12: 1.6008816344316774,
            e01: 0.8732274966252102,
            e02: -1.443517845475657,
            e03: -0.3433865573823061,
            e0123: -1.2191658663388538,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -0.1603332847865951,
            e013: 0.24851868507993088,
            e021: 1.364275594495758,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("wedge_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.16636659199366366,
            e1: -0.7893911545348018,
            e2: -1.203937811627868,
            e3: 0.8589910562556747,
        };
        let r = lib::wedge_rotor_plane(a0, a1);
        check("wedge_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.745406002261116,
            e23: 0.20849351656891393,
            e31: -1.1751642686141803,
            e12: -1.2127371335089558,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::wedge_rotor_plane(a0, a1);
        check("wedge_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e23: 1.9510834632009133,
            e31: -0.3826358193668282,
            e12: -0.12625920648036631,
            e01: 1.2253795265071872,
            e02: -0.7595303712575637,
            e03: -0.16459773193901944,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.25533361457829495,
            e23: 0.8399930076758572,
            e31: 0.252576842986156,
            e12: -0.6628774293112192,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.6209608620971563,
            e032: 0.3111631649461783,
            e013: 1.7870656284887618,
            e021: -0.20803379076479073,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2975158288120973,
            e23: 0.9595298690132,
            e31: 0.29560447632387843,
            e12: 1.7048547891600239,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.18438250157057998,
            e013: -0.20179760279800227,
            e021: 1.3229638651386795,
        };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.3476037389343942,
            e23: -0.15516117140552665,
            e31: -0.6101582080751038,
            e12: -1.2594857446813648,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.3356104841205843,
            e23: -0.019420355714075153,
            e31: 0.006670019310406774,
            e12: 0.08189774023726398,
        };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.5230395204573726,
            e23: -0.08234629013534553,
            e31: 0.3715450151872988,
            e12: -0.5121508022095974,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.18922122176331882,
            e01: -0.41681908761012626,
            e02: 0.7485338118588721,
            e03: -0.6667192858636045,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_translator", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.4712179586274425,
            e23: -0.3638137045244154,
            e31: -2.18617331039682,
            e12: 0.013568425910739755,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_translator", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.13447195908752974,
            e23: -0.30915164411557056,
            e31: -0.6590030826860829,
            e12: -1.0804440956343109,
            e01: 0.17297564803908452,
            e02: 2.1769520599292815,
            e03: -0.6415467761255008,
            e0123: -0.21450674446181217,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.39565309717428687,
            e23: -1.0524894329866763,
            e31: -0.22826263523461635,
            e12: 0.5018887596838991,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_plane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.1046458169953788,
            e1: -1.102880353347253,
            e2: -1.5003158704324442,
            e3: 1.671706144934935,
        };
        let r = lib::wedge_translator_plane(a0, a1);
        check("wedge_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3277858646216495,
            e01: -1.3013264754528906,
            e02: 0.8574255650436251,
            e03: 0.17758437108805541,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::wedge_translator_plane(a0, a1);
        check("wedge_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.9010600760586344,
            e31: 0.06974533496103935,
            e12: 0.080751919829901,
            e01: -0.17965781458522045,
            e02: -1.2042259033717642,
            e03: -0.7122764774541126,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "s", r.s, 0.0, 1.0);
        check("wedge_translator_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.6374083263141108,
            e01: -2.427677912401754,
            e02: 1.2893412163118154,
            e03: -0.3755182868951544,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "s", r.s, 0.0, 1.0);
        check("wedge_translator_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.3679198482283702,
            e032: 0.6262838829886289,
            e013: 1.2481169513353831,
            e021: -1.721551870572375,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3532319442745782,
            e01: 0.32390558278441595,
            e02: -0.21108641733920488,
            e03: 1.1270800203647597,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.1259897980101855,
            e013: -1.7685288465674205,
            e021: -0.4758033422625121,
        };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3588579404482454,
            e01: -0.25842418487109176,
            e02: -1.5488037945452788,
            e03: -1.7736172526111864,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.7123153529828263,
            e23: 0.7875673353010966,
            e31: -0.7082910401639994,
            e12: 0.6375237779700434,
        };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3778098233676309,
            e01: 0.3166224718136298,
            e02: 1.0316155551744333,
            e03: -0.8884815359763896,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.4950792928147724,
            e01: 0.3914909106920125,
            e02: 0.4140418021793736,
            e03: 1.1160884140445686,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.12407463147984814,
            e01: -1.7056265073643964,
            e02: -0.5278475113046511,
            e03: 0.84749774630179,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.5747361012668156,
            e23: 0.041635485409485876,
            e31: 0.44462936819327337,
            e12: -1.2914482831090615,
            e01: -0.570007854379209,
            e02: 0.1180909917467443,
            e03: -2.288984501708972,
            e0123: -0.6933958886670704,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.27065562093017603,
            e01: 0.40249676432789766,
            e02: -1.0031306753473217,
            e03: -0.9559050637404808,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.3434205091132253,
            e1: 1.8282351401613761,
            e2: -2.0682699356160676,
            e3: 1.7844847730061137,
        };
        let r = lib::wedge_motor_plane(a0, a1);
        check("wedge_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.49950792461914195,
            e23: -0.3042672944811088,
            e31: 0.06872636895288972,
            e12: 1.0266147339328286,
            e01: -0.8958447808593231,
            e02: 0.693222922739253,
            e03: 1.4564577570082613,
            e0123: -0.2504760000345474,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::wedge_motor_plane(a0, a1);
        check("wedge_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_plane", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.8375837495707117,
            e31: 0.25636937799461584,
            e12: 0.514846643342866,
            e01: -0.32147789279843525,
            e02: -0.39662836041938426,
            e03: -0.5004478423062507,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "s", r.s, 0.0, 1.0);
        check("wedge_motor_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.2509093502679338,
            e23: 0.1378019641129503,
            e31: 0.7238198266911693,
            e12: -0.5376403324161764,
            e01: -0.31843236770616123,
            e02: -0.46103607456296897,
            e03: 1.2334092779828585,
            e0123: -0.0007671577395021165,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "s", r.s, 0.0, 1.0);
        check("wedge_motor_line", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_line", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_line", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_line", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_line", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_line", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.8452611734106337,
            e032: 0.8763289892210314,
            e013: 0.7054619569681739,
            e021: -0.12385197157033155,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.06770844344313787,
            e23: 0.4489105525153197,
            e31: -0.49168892394233715,
            e12: -0.4291454867988401,
            e01: 0.922177802196295,
            e02: 0.4845936230365106,
            e03: 0.4101068449724156,
            e0123: -0.6307916812178486,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_point", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_point", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.9171720918768923,
            e013: 1.1322632176306096,
            e021: 0.7383747363847755,
        };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4966926526087747,
            e23: 0.5098069810594883,
            e31: 0.06619837263192968,
            e12: 2.536788156109517,
            e01: 0.3354565015224786,
            e02: 1.8038060599524526,
            e03: -0.6089355924795454,
            e0123: 0.8508523635630039,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("wedge_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.5688788701212933,
            e23: 1.2606196758205945,
            e31: 0.5990012079701522,
            e12: -0.082108963891719,
        };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.1334633653545645,
            e23: -0.51972615393443,
            e31: 0.5153889413431275,
            e12: 0.9249822519387763,
            e01: 0.12315318833748944,
            e02: -0.8208695388763154,
            e03: 0.8392320730981765,
            e0123: -0.9351394612042453,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.9162328635450725,
            e01: 1.205897067190259,
            e02: -1.2714317050486694,
            e03: -1.0750871411349066,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_translator", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.031872005279268,
            e23: -0.73168926807031,
            e31: 0.947212918133806,
            e12: -0.29961014273535264,
            e01: 0.3179112650123253,
            e02: -0.48436103823768795,
            e03: -0.6560869720692625,
            e0123: -0.49881450986018894,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_translator", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_translator", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.2385619324031034,
            e23: 0.3927304228177152,
            e31: -0.48562818885442177,
            e12: 0.018030981180213516,
            e01: 0.15615166217337,
            e02: 0.090731712277505,
            e03: -0.2337846478753987,
            e0123: -0.37866788641358723,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.15463547387368776,
            e23: 0.29507479783224905,
            e31: 0.9217730051475238,
            e12: 0.09865738271984296,
            e01: 0.2971612716839678,
            e02: -0.09577381691049335,
            e03: 1.12995251087933,
            e0123: -0.056112837756340433,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn join_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -2.185818354983263,
            e032: 0.2921675588763697,
            e013: 1.6130916164664932,
            e021: -0.5524384621244142,
        };
        let r = lib::join_plane_point(a0, a1);
        check("join_plane_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.645235843742132,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.28123934888045016,
            e032: 1.0390010608893199,
            e013: 0.22303464030937084,
            e021: 0.3483588967214067,
        };
        let r = lib::join_plane_point(a0, a1);
        check("join_plane_point", "s", r, -0.1814657085684, 1.0);
    }
}

#[test]
fn join_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.43224819977600826,
            e013: 0.5253156412225669,
            e021: -0.29384274920078207,
        };
        let r = lib::join_plane_direction(a0, a1);
        check("join_plane_direction", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.19061360561742013,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.3699903444176334,
            e013: 1.4372369736343324,
            e021: -0.08661612480709546,
        };
        let r = lib::join_plane_direction(a0, a1);
        check("join_plane_direction", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.4989086725209857,
            e23: 0.8921706698338934,
            e31: -0.4395050069666187,
            e12: 0.15958431372995388,
            e01: -0.8545993969834336,
            e02: -0.2929064882570052,
            e03: -1.4023181876959414,
            e0123: 0.19427858866357145,
        };
        let r = lib::join_plane_motor(a0, a1);
        check("join_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("join_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("join_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("join_plane_motor", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 1.0274724853774917,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.1358523683096493,
            e23: -0.8212943019458083,
            e31: 0.0828440095018822,
            e12: -1.5584546031475301,
            e01: 0.5833391481441536,
            e02: -0.69538170961538,
            e03: 1.0236526004345172,
            e0123: -0.08164825451221874,
        };
        let r = lib::join_plane_motor(a0, a1);
        check("join_plane_motor", "e0", r.e0, -0.0838913349904, 1.0);
        check("join_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("join_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("join_plane_motor", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 1.1675223139757203,
            e31: 2.757439850027907,
            e12: 0.4120296687701206,
            e01: -2.292593351795427,
            e02: -0.14033732192398787,
            e03: 0.5604701404659836,
        };
        let r = lib::join_line_line(a0, a1);
        check("join_line_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 1.0924145756159183,
            e02: 0.6607094996272634,
            e03: 0.0031019687041061697,
        };
        let a1 = lib::Line {
            e23: 0.883045133702014,
            e31: -0.15950082738861288,
            e12: -0.5463919968699049,
            e01: 0.06864943848875,
            e02: 0.6070580071656823,
            e03: -0.8359172356861535,
        };
        let r = lib::join_line_line(a0, a1);
        check("join_line_line", "s", r, 0.8575727722543, 1.0);
    }
}

#[test]
fn join_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.06079235780968976,
            e032: 1.094445591695179,
            e013: 0.7416409684458619,
            e021: -1.494457740927146,
        };
        let r = lib::join_line_point(a0, a1);
        check("join_line_point", "e0", r.e0, 0.0, 1.0);
        check("join_line_point", "e1", r.e1, 0.0, 1.0);
        check("join_line_point", "e2", r.e2, 0.0, 1.0);
        check("join_line_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -1.9880102444522696,
            e02: 1.4855373060313959,
            e03: 0.6671113182391302,
        };
        let a1 = lib::Point {
            e123: -1.5893506448000472,
            e032: 0.003304426776286845,
            e013: -0.49906811068964047,
            e021: -1.7155237668863235,
        };
        let r = lib::join_line_point(a0, a1);
        check(
            "join_line_point",
            "e0",
            r.e0,
            1.892398852561,
            3.159645363889,
        );
        check(
            "join_line_point",
            "e1",
            r.e1,
            3.159645363889,
            3.159645363889,
        );
        check(
            "join_line_point",
            "e2",
            r.e2,
            -2.361039675216,
            3.159645363889,
        );
        check(
            "join_line_point",
            "e3",
            r.e3,
            -1.060273803797,
            3.159645363889,
        );
    }
}

#[test]
fn join_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.03507783255429884,
            e013: 0.03137274884137709,
            e021: -0.47402331615316384,
        };
        let r = lib::join_line_direction(a0, a1);
        check("join_line_direction", "e0", r.e0, 0.0, 1.0);
        check("join_line_direction", "e1", r.e1, 0.0, 1.0);
        check("join_line_direction", "e2", r.e2, 0.0, 1.0);
        check("join_line_direction", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.32140169173110067,
            e02: 0.9693652614448516,
            e03: -0.08634322810083925,
        };
        let a1 = lib::Direction {
            e032: 1.7662544921439856,
            e013: 0.7421878649734776,
            e021: 0.06786673674828804,
        };
        let r = lib::join_line_direction(a0, a1);
        check("join_line_direction", "e0", r.e0, -0.145914118837, 1.0);
        check("join_line_direction", "e1", r.e1, 0.0, 1.0);
        check("join_line_direction", "e2", r.e2, 0.0, 1.0);
        check("join_line_direction", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.96474984863115,
            e23: -0.4416192358822036,
            e31: -0.9662491478033592,
            e12: 0.08579819922139538,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.90230629722539,
            e02: -2.26276022754777,
            e03: -1.047686162465766,
        };
        let a1 = lib::Rotor {
            s: 0.2444673805923483,
            e23: -0.7909858382249916,
            e31: -0.5385984482762679,
            e12: -0.9884919070521585,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r, 1.54063693726, 1.54063693726);
    }
}

#[test]
fn join_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.0038475685327102,
            e01: -1.7115418406765108,
            e02: -0.7842218280843198,
            e03: 0.565711667283397,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -2.370373457460943,
            e02: -0.028986435283305145,
            e03: -0.5381680655371756,
        };
        let a1 = lib::Translator {
            s: -0.44056251165216587,
            e01: 0.4289375974773502,
            e02: 0.5794616997737558,
            e03: -0.0682530694728926,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.9947189762356166,
            e23: -0.8296284497419628,
            e31: -0.08191443085859997,
            e12: -0.6327071372224856,
            e01: -1.7568597608658727,
            e02: 1.2965914579900704,
            e03: 2.445285594173597,
            e0123: -0.841624931788863,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r.s, 0.0, 1.0);
        check("join_line_motor", "e23", r.e23, 0.0, 1.0);
        check("join_line_motor", "e31", r.e31, 0.0, 1.0);
        check("join_line_motor", "e12", r.e12, 0.0, 1.0);
        check("join_line_motor", "e01", r.e01, 0.0, 1.0);
        check("join_line_motor", "e02", r.e02, 0.0, 1.0);
        check("join_line_motor", "e03", r.e03, 0.0, 1.0);
        check("join_line_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.6462426220347076,
            e02: 0.9703476828633334,
            e03: -0.005807569422161414,
        };
        let a1 = lib::Motor {
            s: 1.9695910611453942,
            e23: 0.0050457858629812434,
            e31: 0.9009974308761571,
            e12: 0.90634770608808,
            e01: -1.4960791133545754,
            e02: -0.8977850239382286,
            e03: 1.344905275119247,
            e0123: -0.5473683593677895,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r.s, 0.8657562902065, 1.0);
        check("join_line_motor", "e23", r.e23, 0.0, 1.0);
        check("join_line_motor", "e31", r.e31, 0.0, 1.0);
        check("join_line_motor", "e12", r.e12, 0.0, 1.0);
        check("join_line_motor", "e01", r.e01, 0.3537327637767, 1.0);
        check("join_line_motor", "e02", r.e02, -0.5311376191852, 1.0);
        check("join_line_motor", "e03", r.e03, 0.003178879746523, 1.0);
        check("join_line_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn join_point_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: 1.7631627860832901,
            e1: 0.5595817144297685,
            e2: 1.3600915465176098,
            e3: 0.10091770805453594,
        };
        let r = lib::join_point_plane(a0, a1);
        check("join_point_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.3453413271660532,
            e013: -0.35579435132583737,
            e021: -0.878018823890482,
        };
        let a1 = lib::Plane {
            e0: -2.5002898886639304,
            e1: 1.0419733454174032,
            e2: 1.0756390266624523,
            e3: 0.47860071819487104,
        };
        let r = lib::join_point_plane(a0, a1);
        check("join_point_plane", "s", r, 1.162763187433, 1.162763187433);
    }
}

#[test]
fn join_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.28203094518324046,
            e31: 0.8089746356756677,
            e12: -0.5467171487494733,
            e01: -2.5496086944532976,
            e02: 1.2097463766043164,
            e03: -0.30733210597556465,
        };
        let r = lib::join_point_line(a0, a1);
        check("join_point_line", "e0", r.e0, 0.0, 1.0);
        check("join_point_line", "e1", r.e1, 0.0, 1.0);
        check("join_point_line", "e2", r.e2, 0.0, 1.0);
        check("join_point_line", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.17535497802102729,
            e013: 0.5092595526712029,
            e021: -0.6488786188729803,
        };
        let a1 = lib::Line {
            e23: -0.8755525919317263,
            e31: 2.3985026528055395,
            e12: -2.00653593936631,
            e01: -2.07439516996856,
            e02: -0.8987690382025093,
            e03: 0.44967048635760526,
        };
        let r = lib::join_point_line(a0, a1);
        check("join_point_line", "e0", r.e0, 0.3857327630486, 1.0);
        check("join_point_line", "e1", r.e1, -0.5344894938153, 1.0);
        check("join_point_line", "e2", r.e2, -0.2162712910573, 1.0);
        check("join_point_line", "e3", r.e3, -0.02529414134117, 1.0);
    }
}

#[test]
fn join_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: 1.8665927858743654,
            e032: -1.91786443953973,
            e013: 0.4439145907805495,
            e021: 1.08428185321201,
        };
        let r = lib::join_point_point(a0, a1);
        check("join_point_point", "e23", r.e23, 0.0, 1.0);
        check("join_point_point", "e31", r.e31, 0.0, 1.0);
        check("join_point_point", "e12", r.e12, 0.0, 1.0);
        check("join_point_point", "e01", r.e01, 0.0, 1.0);
        check("join_point_point", "e02", r.e02, 0.0, 1.0);
        check("join_point_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.5147891761448499,
            e013: -0.24707089677629354,
            e021: -1.2781407583056212,
        };
        let a1 = lib::Point {
            e123: -0.20645289343265905,
            e032: 0.8738680933164041,
            e013: 1.494465913034698,
            e021: 0.3312403254771767,
        };
        let r = lib::join_point_point(a0, a1);
        check(
            "join_point_point",
            "e23",
            r.e23,
            -0.1062797149229,
            1.828297951084,
        );
        check(
            "join_point_point",
            "e31",
            r.e31,
            -0.05100850152247,
            1.828297951084,
        );
        check(
            "join_point_point",
            "e12",
            r.e12,
            -0.2638758577664,
            1.828297951084,
        );
        check(
            "join_point_point",
            "e01",
            r.e01,
            1.828297951084,
            1.828297951084,
        );
        check(
            "join_point_point",
            "e02",
            r.e02,
            -0.9464074931922,
            1.828297951084,
        );
        check(
            "join_point_point",
            "e03",
            r.e03,
            -0.5534275026678,
            1.828297951084,
        );
    }
}

#[test]
fn join_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.07693118590161158,
            e013: -0.7485677849384675,
            e021: -0.08876982778903894,
        };
        let r = lib::join_point_direction(a0, a1);
        check("join_point_direction", "e23", r.e23, 0.0, 1.0);
        check("join_point_direction", "e31", r.e31, 0.0, 1.0);
        check("join_point_direction", "e12", r.e12, 0.0, 1.0);
        check("join_point_direction", "e01", r.e01, 0.0, 1.0);
        check("join_point_direction", "e02", r.e02, 0.0, 1.0);
        check("join_point_direction", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.1234469165541499,
            e013: 1.3549212959801706,
            e021: 0.3319657900591233,
        };
        let a1 = lib::Direction {
            e032: -1.9501225896494663,
            e013: -0.8196687946627593,
            e021: 2.0544202052679243,
        };
        let r = lib::join_point_direction(a0, a1);
        check("join_point_direction", "e23", r.e23, 0.0, 3.055679686016);
        check("join_point_direction", "e31", r.e31, 0.0, 3.055679686016);
        check("join_point_direction", "e12", r.e12, 0.0, 3.055679686016);
        check(
            "join_point_direction",
            "e01",
            r.e01,
            3.055679686016,
            3.055679686016,
        );
        check(
            "join_point_direction",
            "e02",
            r.e02,
            -0.900985825832,
            3.055679686016,
        );
        check(
            "join_point_direction",
            "e03",
            r.e03,
            2.541077041191,
            3.055679686016,
        );
    }
}

#[test]
fn join_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.8386584774044223,
            e23: -1.5667690777182068,
            e31: 0.5737803931813801,
            e12: 0.2013184052471693,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_point_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_point_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_point_rotor", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 2.9511988065742987,
            e013: 2.058406795958829,
            e021: 1.9338559233336123,
        };
        let a1 = lib::Rotor {
            s: -0.47655339106715633,
            e23: 0.011320944088041312,
            e31: 0.11256601175958575,
            e12: -2.1327951485442913,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 6.316195571834);
        check(
            "join_point_rotor",
            "e1",
            r.e1,
            4.607846476759,
            6.316195571834,
        );
        check(
            "join_point_rotor",
            "e2",
            r.e2,
            -6.316195571834,
            6.316195571834,
        );
        check(
            "join_point_rotor",
            "e3",
            r.e3,
            -0.3089015713182,
            6.316195571834,
        );
    }
}

#[test]
fn join_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.0125249315601843,
            e01: 0.8474378158763205,
            e02: 0.4500650794161335,
            e03: 0.46898445216146445,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, 0.0, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
        check("join_point_translator", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.13879989314694538,
            e013: -0.7196641672475539,
            e021: -0.005771750799017301,
        };
        let a1 = lib::Translator {
            s: -0.4349193440617005,
            e01: 0.952937694699448,
            e02: 0.3774188284343855,
            e03: -1.0273622802397941,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, 0.1334174776069, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
        check("join_point_translator", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3025058014364285,
            e23: -0.3002626565547277,
            e31: -0.8169823641211953,
            e12: 0.474232606661505,
            e01: -0.559420554540278,
            e02: 0.009568832873438578,
            e03: 1.5032213399395682,
            e0123: -0.20118038094443777,
        };
        let r = lib::join_point_motor(a0, a1);
        check("join_point_motor", "e0", r.e0, 0.0, 1.0);
        check("join_point_motor", "e1", r.e1, 0.0, 1.0);
        check("join_point_motor", "e2", r.e2, 0.0, 1.0);
        check("join_point_motor", "e3", r.e3, 0.0, 1.0);
        check("join_point_motor", "e123", r.e123, 0.0, 1.0);
        check("join_point_motor", "e032", r.e032, 0.0, 1.0);
        check("join_point_motor", "e013", r.e013, 0.0, 1.0);
        check("join_point_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -1.6354800310684683,
            e013: 0.6480633583409877,
            e021: -1.7279913915146037,
        };
        let a1 = lib::Motor {
            s: -0.40937754397311005,
            e23: -0.6884266359157796,
            e31: 0.5250375787951623,
            e12: 0.31507929722602923,
            e01: -1.378871889781977,
            e02: -1.7489525058479105,
            e03: 0.5952678666480237,
            e0123: 1.0268352865829473,
        };
        let r = lib::join_point_motor(a0, a1);
        check(
            "join_point_motor",
            "e0",
            r.e0,
            -0.09306765740833,
            1.774362535719,
        );
        check(
            "join_point_motor",
            "e1",
            r.e1,
            -1.111451763884,
            1.774362535719,
        );
        check(
            "join_point_motor",
            "e2",
            r.e2,
            -1.704901199368,
            1.774362535719,
        );
        check(
            "join_point_motor",
            "e3",
            r.e3,
            0.4125443980371,
            1.774362535719,
        );
        check("join_point_motor", "e123", r.e123, 0.0, 1.774362535719);
        check(
            "join_point_motor",
            "e032",
            r.e032,
            -1.679368606403,
            1.774362535719,
        );
        check(
            "join_point_motor",
            "e013",
            r.e013,
            0.665454324286,
            1.774362535719,
        );
        check(
            "join_point_motor",
            "e021",
            r.e021,
            -1.774362535719,
            1.774362535719,
        );
    }
}

#[test]
fn join_direction_plane_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Plane {
            e0: 1.7623890137538507,
            e1: 1.5024635263145376,
            e2: -1.124233452098506,
            e3: 0.178054476355515,
        };
        let r = lib::join_direction_plane(a0, a1);
        check("join_direction_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.3071060312230241,
            e013: -0.4153235160863967,
            e021: -0.8877086912871309,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::join_direction_plane(a0, a1);
        check("join_direction_plane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_direction_line_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.3055297912627257,
            e31: -0.15580275166741991,
            e12: 1.1293673985745245,
            e01: 0.4806126817158518,
            e02: 0.9153855152630102,
            e03: -0.3727103623372693,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "e0", r.e0, 0.0, 1.0);
        check("join_direction_line", "e1", r.e1, 0.0, 1.0);
        check("join_direction_line", "e2", r.e2, 0.0, 1.0);
        check("join_direction_line", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -1.9056031481457865,
            e013: -1.0996586558410397,
            e021: 0.262852954370319,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "e0", r.e0, 0.0, 1.0);
        check("join_direction_line", "e1", r.e1, 0.0, 1.0);
        check("join_direction_line", "e2", r.e2, 0.0, 1.0);
        check("join_direction_line", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_direction_point_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.16307841868899772,
            e032: -0.6761565862105889,
            e013: 0.5044831940917968,
            e021: 1.977816719778037,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e23", r.e23, 0.0, 1.0);
        check("join_direction_point", "e31", r.e31, 0.0, 1.0);
        check("join_direction_point", "e12", r.e12, 0.0, 1.0);
        check("join_direction_point", "e01", r.e01, 0.0, 1.0);
        check("join_direction_point", "e02", r.e02, 0.0, 1.0);
        check("join_direction_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 1.916227946008477,
            e013: -1.4228821495956274,
            e021: -0.8059399201795583,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e23", r.e23, 0.0, 1.0);
        check("join_direction_point", "e31", r.e31, 0.0, 1.0);
        check("join_direction_point", "e12", r.e12, 0.0, 1.0);
        check("join_direction_point", "e01", r.e01, 0.0, 1.0);
        check("join_direction_point", "e02", r.e02, 0.0, 1.0);
        check("join_direction_point", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn join_direction_direction_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.5647340522663622,
            e013: -1.6908643527721974,
            e021: 1.2154875349755303,
        };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "s", r.s, 0.0, 1.0);
        check("join_direction_direction", "e01", r.e01, 0.0, 1.0);
        check("join_direction_direction", "e02", r.e02, 0.0, 1.0);
        check("join_direction_direction", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 2.1797030857878883,
            e013: 0.29553753000474736,
            e021: -0.8005103150213265,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "s", r.s, 0.0, 1.0);
        check("join_direction_direction", "e01", r.e01, 0.0, 1.0);
        check("join_direction_direction", "e02", r.e02, 0.0, 1.0);
        check("join_direction_direction", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn join_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.06917372931791411,
            e23: 0.4202546955519966,
            e31: -2.523790094881501,
            e12: 1.8569250275062075,
        };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_rotor", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: 0.09116202875113351,
            e013: -0.5598994502708262,
            e021: -0.3327583016938094,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_rotor", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.37754376158536357,
            e01: 0.24741234850544247,
            e02: 0.49079785422197836,
            e03: 0.07489368101623622,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
        check("join_direction_translator", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -0.02079642048411065,
            e013: 0.4197525120537918,
            e021: 0.6067719577109809,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
        check("join_direction_translator", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.134897879968172,
            e23: -0.13574068162523842,
            e31: -0.0616954700803493,
            e12: -2.1447948624827604,
            e01: -0.9324099109385611,
            e02: 1.9133942297621451,
            e03: 0.10630203434595724,
            e0123: -0.33693599608361313,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("join_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e032: -0.5360884141641259,
            e013: -0.4143452671696902,
            e021: 1.4126304762655675,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_motor", "e032", r.e032, 0.0, 1.0);
        check("join_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_motor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.860264429883542,
            e31: -0.6577200328568468,
            e12: 0.419315941690128,
            e01: -1.3318527665421904,
            e02: 1.2913015096232212,
            e03: 0.39796266077890696,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.0196082541620766,
            e23: 1.2934641900485222,
            e31: 0.4412577828746863,
            e12: -0.915316057453944,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.6926930768657964,
            e032: 2.07578395814759,
            e013: -0.8745080418097735,
            e021: -1.077288271834917,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1396036536229892,
            e23: 0.5799798204571356,
            e31: -0.695897392713629,
            e12: -0.38802154101436004,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_point", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.22336124848223374,
            e013: 0.6782106377887387,
            e021: 1.6975570027090294,
        };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_direction", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.23513471792866986,
            e23: -0.9984718111826351,
            e31: 0.5172173402503769,
            e12: -0.647147849985841,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_direction", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.3466520022284234,
            e01: -0.06973213006218587,
            e02: 0.43673517507208287,
            e03: -0.48824773254798837,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.6061709556518169,
            e23: 0.746113609286704,
            e31: -0.08780175794442355,
            e12: 0.456301334411597,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.3187922326633619,
            e23: 1.305032801269177,
            e31: 1.2968999161112673,
            e12: 0.22958217720988278,
            e01: -0.6317640247683173,
            e02: 0.8857308627573259,
            e03: 2.229256924835515,
            e0123: 1.7872328657231211,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "s", r.s, 0.0, 1.0);
        check("join_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("join_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("join_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.1526895241621337,
            e23: -1.387870416717619,
            e31: -1.1169848421013402,
            e12: -1.2705098928067633,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "s", r.s, 0.0, 1.0);
        check("join_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("join_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("join_rotor_motor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn join_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.58152070777444,
            e31: 0.8992257288967492,
            e12: -1.574270213932731,
            e01: 0.09611820832689374,
            e02: 0.3018289224462599,
            e03: -1.241609728308376,
        };
        let r = lib::join_translator_line(a0, a1);
        check("join_translator_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.00026140620816333693,
            e01: 0.06875676395953571,
            e02: -1.1056509677882385,
            e03: -0.11984978973479027,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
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
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.09072264900348873,
            e032: 0.5482157661970015,
            e013: -1.5421271475070122,
            e021: 0.8878657220378706,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
        check("join_translator_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 2.678212981927465,
            e01: -0.6807853424156004,
            e02: -0.6406077537998575,
            e03: 2.552651559435344,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
        check("join_translator_point", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: -1.5210837335919782,
            e013: -0.6816270860852515,
            e021: -0.9850512493940822,
        };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
        check("join_translator_direction", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7717349876463125,
            e01: 0.3852907809231748,
            e02: -0.11361809846339772,
            e03: -1.1487882509233123,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
        check("join_translator_direction", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.2185364844027545,
            e23: -0.2721156425162255,
            e31: 1.060590508197668,
            e12: -2.6914606910383805,
        };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.17647000453700445,
            e01: 0.7407653164250789,
            e02: -1.948006645403988,
            e03: -0.3509430135369723,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.18525182370726687,
            e23: 1.010418401979866,
            e31: 0.015588309004218138,
            e12: 0.36463544550209015,
            e01: 0.7487191357890699,
            e02: -1.3580247237953775,
            e03: 0.21633307083787337,
            e0123: -0.06761765785281794,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "s", r.s, 0.0, 1.0);
        check("join_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("join_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("join_translator_motor", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.25646547370047723,
            e01: 1.632746726197633,
            e02: -1.782379172383748,
            e03: 1.4580380295742963,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "s", r.s, 0.0, 1.0);
        check("join_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("join_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("join_translator_motor", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn join_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: -2.426370562496912,
            e1: 0.22450082315568065,
            e2: 2.367470000013871,
            e3: 0.38977365838871897,
        };
        let r = lib::join_motor_plane(a0, a1);
        check("join_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_motor_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.6516633746947371,
            e23: 0.5543862424482789,
            e31: -0.5324977938659256,
            e12: -1.146990037884952,
            e01: -0.5295510026161339,
            e02: -0.7304706097817327,
            e03: 1.1899201251759297,
            e0123: -0.4509144221908304,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::join_motor_plane(a0, a1);
        check("join_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_motor_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn join_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: 1.571888884479058,
            e31: -0.7454928954972905,
            e12: 0.8857484955393703,
            e01: 1.217428710622277,
            e02: 1.7864687619586712,
            e03: 0.8077239371365771,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r.s, 0.0, 1.0);
        check("join_motor_line", "e23", r.e23, 0.0, 1.0);
        check("join_motor_line", "e31", r.e31, 0.0, 1.0);
        check("join_motor_line", "e12", r.e12, 0.0, 1.0);
        check("join_motor_line", "e01", r.e01, 0.0, 1.0);
        check("join_motor_line", "e02", r.e02, 0.0, 1.0);
        check("join_motor_line", "e03", r.e03, 0.0, 1.0);
        check("join_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.4296186400751898,
            e23: 3.5559877372939988,
            e31: -0.9939959212777794,
            e12: 1.0842517361317585,
            e01: 0.4626741402941363,
            e02: -1.4576950044737225,
            e03: -0.06283225544229769,
            e0123: -0.09097437680836248,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r.s, 0.0, 1.0);
        check("join_motor_line", "e23", r.e23, 0.0, 1.0);
        check("join_motor_line", "e31", r.e31, 0.0, 1.0);
        check("join_motor_line", "e12", r.e12, 0.0, 1.0);
        check("join_motor_line", "e01", r.e01, 0.0, 1.0);
        check("join_motor_line", "e02", r.e02, 0.0, 1.0);
        check("join_motor_line", "e03", r.e03, 0.0, 1.0);
        check("join_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn join_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.0279727637390331,
            e032: 0.3105764575217108,
            e013: 0.18743197084897403,
            e021: 1.4493929557432337,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
        check("join_motor_point", "e3", r.e3, 0.0, 1.0);
        check("join_motor_point", "e123", r.e123, 0.0, 1.0);
        check("join_motor_point", "e032", r.e032, 0.0, 1.0);
        check("join_motor_point", "e013", r.e013, 0.0, 1.0);
        check("join_motor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.39754144183698986,
            e23: -0.894983210804852,
            e31: 1.4112047614330356,
            e12: -2.125034339422745,
            e01: 1.1811334107572986,
            e02: 2.021526212630443,
            e03: -0.02787641899793503,
            e0123: -0.4819617587316509,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
        check("join_motor_point", "e3", r.e3, 0.0, 1.0);
        check("join_motor_point", "e123", r.e123, 0.0, 1.0);
        check("join_motor_point", "e032", r.e032, 0.0, 1.0);
        check("join_motor_point", "e013", r.e013, 0.0, 1.0);
        check("join_motor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn join_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: -1.1228500019547563,
            e013: -0.7231020426010596,
            e021: 0.040073351844057144,
        };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("join_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2.0390991694026175,
            e23: 0.508630986412718,
            e31: 0.4484412439187771,
            e12: -1.384193670395036,
            e01: -0.8807344364041595,
            e02: 1.0992723810788494,
            e03: 0.34403509523618997,
            e0123: 1.4045445474705893,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("join_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn join_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.215042880822852,
            e23: -0.18956499677770694,
            e31: 0.5431216257289457,
            e12: -0.31542503600949223,
        };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "s", r.s, 0.0, 1.0);
        check("join_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("join_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("join_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4265002231998973,
            e23: 0.6013741621017237,
            e31: 2.0423247579088684,
            e12: -1.16359000042065,
            e01: -0.2962848560286689,
            e02: -0.10300874891201223,
            e03: 0.60099640465839,
            e0123: 0.03270068492378021,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "s", r.s, 0.0, 1.0);
        check("join_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("join_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("join_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn join_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.6599046925692623,
            e01: -0.056615290392810734,
            e02: 0.5555166130952766,
            e03: -1.3541965587047564,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "s", r.s, 0.0, 1.0);
        check("join_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("join_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("join_motor_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.24182524609636583,
            e23: 0.7991497318618174,
            e31: 1.242201194065527,
            e12: 0.2109640754542439,
            e01: -0.7833661242648206,
            e02: 1.1437577218088855,
            e03: -0.5467577155876738,
            e0123: 0.9297353628717745,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "s", r.s, 0.0, 1.0);
        check("join_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("join_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("join_motor_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn join_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.5375884951560178,
            e23: -0.18482871064698164,
            e31: 0.4448157037181648,
            e12: -1.6113902339694814,
            e01: -0.6032375336875048,
            e02: -1.1693697305168942,
            e03: 0.6414193720790562,
            e0123: 0.3405346877728951,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "s", r.s, 0.0, 1.0);
        check("join_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("join_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("join_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("join_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("join_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("join_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("join_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5794421218086285,
            e23: 0.7709006634139434,
            e31: 1.0453516344930724,
            e12: 1.144000199779164,
            e01: 1.0497083189579433,
            e02: -0.05697862192783498,
            e03: 2.1548950182028466,
            e0123: 0.10277310826458791,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "s", r.s, 0.0, 1.0);
        check("join_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("join_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("join_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("join_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("join_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("join_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("join_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.0492261778109873,
            e1: -2.0059298707497235,
            e2: 0.7320035007253545,
            e3: -1.3317260112474751,
        };
        let r = lib::lc_plane_plane(a0, a1);
        check("lc_plane_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.7328124639033639,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.611306894539696,
            e1: -0.622516961238448,
            e2: -1.6141855825103106,
            e3: 0.6578667140162612,
        };
        let r = lib::lc_plane_plane(a0, a1);
        check("lc_plane_plane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.104054672174376,
            e31: -0.40757735009858703,
            e12: -0.32712497021515957,
            e01: 0.5297198092182934,
            e02: -0.9759173194504197,
            e03: -0.34880771874388106,
        };
        let r = lib::lc_plane_line(a0, a1);
        check("lc_plane_line", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_line", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_line", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_line", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.2135571081189744,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.7642443510487539,
            e31: -0.7445326160322022,
            e12: -1.26553784460885,
            e01: -0.5107619051797023,
            e02: 1.0072383521191561,
            e03: -0.47733580627239225,
        };
        let r = lib::lc_plane_line(a0, a1);
        check("lc_plane_line", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_line", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_line", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_line", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.7559709235066664,
            e032: 0.34213092743595475,
            e013: 0.397206118179508,
            e021: -1.949848822066542,
        };
        let r = lib::lc_plane_point(a0, a1);
        check("lc_plane_point", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_point", "e31", r.e31, 0.0, 1.0);
        check("lc_plane_point", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_point", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_point", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_point", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.3452266510207097,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Point {
            e123: -3.0325024988443867,
            e032: 0.5837932149912525,
            e013: -0.2753728407268385,
            e021: -0.4806282103410468,
        };
        let r = lib::lc_plane_point(a0, a1);
        check("lc_plane_point", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_point", "e31", r.e31, 0.0, 1.0);
        check("lc_plane_point", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_point", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_point", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_point", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.24265555390656912,
            e013: -1.4044884002469444,
            e021: 0.8366599454852324,
        };
        let r = lib::lc_plane_direction(a0, a1);
        check("lc_plane_direction", "s", r.s, 0.0, 1.0);
        check("lc_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_direction", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.2212456777116295,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.61268131635092,
            e013: -0.4485276108155985,
            e021: 0.013902820785898093,
        };
        let r = lib::lc_plane_direction(a0, a1);
        check("lc_plane_direction", "s", r.s, 0.0, 1.0);
        check("lc_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_direction", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.31896939315493317,
            e23: 0.5445453713086573,
            e31: -0.43408225809316275,
            e12: -0.4487100417800716,
        };
        let r = lib::lc_plane_rotor(a0, a1);
        check("lc_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_rotor", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.13795826287066187,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.4867272134700038,
            e23: -0.40589543506024894,
            e31: -0.06053495338381144,
            e12: 0.7800930241963208,
        };
        let r = lib::lc_plane_rotor(a0, a1);
        check("lc_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_rotor", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_translator_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.5770817189326785,
            e01: 0.162061827477746,
            e02: 1.7233440975901628,
            e03: -0.34257297763384387,
        };
        let r = lib::lc_plane_translator(a0, a1);
        check("lc_plane_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_translator", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.9650259161767187,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.1647829848343079,
            e01: -0.6132551552007168,
            e02: 1.0711797773193434,
            e03: 0.4468482806069136,
        };
        let r = lib::lc_plane_translator(a0, a1);
        check("lc_plane_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_translator", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_translator", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.44207252695323307,
            e23: -2.4620833304702288,
            e31: -1.4431895002668005,
            e12: -1.1033303684742717,
            e01: -0.5185192030822765,
            e02: 1.0023756836401643,
            e03: 1.0509240723749647,
            e0123: 0.4623810467965508,
        };
        let r = lib::lc_plane_motor(a0, a1);
        check("lc_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_plane_motor", "e123", r.e123, 0.0, 1.0);
        check("lc_plane_motor", "e032", r.e032, 0.0, 1.0);
        check("lc_plane_motor", "e013", r.e013, 0.0, 1.0);
        check("lc_plane_motor", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.5605286847337826,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.5326769464564554,
            e23: 1.359740071118391,
            e31: 0.4027251668868165,
            e12: 0.8941193242497104,
            e01: 0.5328952371279588,
            e02: 1.6905719168327276,
            e03: -0.6664948129838798,
            e0123: -1.7444965970014858,
        };
        let r = lib::lc_plane_motor(a0, a1);
        check("lc_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_plane_motor", "e123", r.e123, 0.0, 1.0);
        check("lc_plane_motor", "e032", r.e032, 0.0, 1.0);
        check("lc_plane_motor", "e013", r.e013, 0.0, 1.0);
        check("lc_plane_motor", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.2662768051706039,
            e31: 1.9626336068662105,
            e12: -0.27548207027555843,
            e01: 1.1304977001582333,
            e02: -1.7720188685365883,
            e03: -0.24614553114751608,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.7604811511762669,
            e02: -0.49045719974796737,
            e03: -0.6951347751542578,
        };
        let a1 = lib::Line {
            e23: 0.10220893267819442,
            e31: -1.4685953048592373,
            e12: 0.01335242210142959,
            e01: -0.77480096998999,
            e02: 1.0447791687970212,
            e03: -1.6270455600745917,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.8631751570864142,
            e032: -1.1507003027383584,
            e013: -0.018007092372802524,
            e021: -2.147055657841377,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
        check("lc_line_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.8099367875875383,
            e02: 1.0948388941034706,
            e03: 1.0621549996541912,
        };
        let a1 = lib::Point {
            e123: 1.3293865267663638,
            e032: 0.7539767961532396,
            e013: 0.9080387664381051,
            e021: 0.709430456191077,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
        check("lc_line_point", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.84131963634062,
            e013: 0.9004964894631549,
            e021: -0.3711689864332535,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_line_direction", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.9175164401622938,
            e02: -0.4432778548691274,
            e03: 1.7454598511972248,
        };
        let a1 = lib::Direction {
            e032: -0.004260142184758249,
            e013: -1.126497146156094,
            e021: 0.7166809974571333,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_line_direction", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.21603169470304528,
            e23: -0.9025209039213049,
            e31: 0.4230698332560484,
            e12: -1.585985152664864,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.4305735844270367,
            e02: 0.5417046488671061,
            e03: 0.009624075676553797,
        };
        let a1 = lib::Rotor {
            s: 0.5302098782547522,
            e23: -1.6508138251751476,
            e31: -1.3121080452328175,
            e12: 0.137407279665127,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.28191206706322763,
            e23: 1.0961126352756534,
            e31: 0.6004662370746537,
            e12: -1.6311731478755074,
            e01: -0.593463858526524,
            e02: -0.5504607687889107,
            e03: 0.08854261991267545,
            e0123: 0.5236480802059781,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "s", r.s, 0.0, 1.0);
        check("lc_line_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_line_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_line_motor", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.18271101214569743,
            e02: 0.5013557656670332,
            e03: -1.0682767643609876,
        };
        let a1 = lib::Motor {
            s: -0.17604434773652683,
            e23: 0.7837180477848076,
            e31: -0.706909395332452,
            e12: 0.3092159762356933,
            e01: 1.1243974470815608,
            e02: 0.21171355310650483,
            e03: -1.9887405721521825,
            e0123: -0.11919360556967365,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "s", r.s, 0.0, 1.0);
        check("lc_line_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_line_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_line_motor", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.47734481638052173,
            e032: -1.7858758813292637,
            e013: 0.260668416425268,
            e021: -0.7862724053881546,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.10917227082891451,
            e013: 0.42223389961765123,
            e021: 0.7690587209990192,
        };
        let a1 = lib::Point {
            e123: -0.08891142448865992,
            e032: 0.3723088422482083,
            e013: -0.5191003869685743,
            e021: 0.50381566908632,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.3235372957032732,
            e23: -0.643834001753635,
            e31: -0.02515913483126862,
            e12: 0.49698284974421586,
            e01: -0.2615901983198673,
            e02: 0.3339004380743608,
            e03: -0.6321753966591019,
            e0123: -0.5450736442077161,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_point_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_point_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_point_motor", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.6310021402763086,
            e013: 1.2300082517237994,
            e021: -1.0841963909301913,
        };
        let a1 = lib::Motor {
            s: -1.738254759288201,
            e23: -0.7269336532870696,
            e31: 0.356660863584162,
            e12: 0.2975970094915842,
            e01: 0.3093892594098765,
            e02: -1.6226957169967346,
            e03: 1.0979356556252324,
            e0123: 0.27886078226137645,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_point_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_point_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_point_motor", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Plane {
            e0: -0.4191463089140702,
            e1: -0.060524035460912104,
            e2: 2.0750359269345346,
            e3: -1.2905921317761868,
        };
        let r = lib::lc_rotor_plane(a0, a1);
        check("lc_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.05133748972249945,
            e23: -0.4973712897052849,
            e31: 1.0099686330146038,
            e12: 3.024029665988761,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::lc_rotor_plane(a0, a1);
        check("lc_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.328198365313,
            e31: 0.3209778010275887,
            e12: 0.23156740058411146,
            e01: -1.9170116894923217,
            e02: 1.4784281208861951,
            e03: 0.956619982587777,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "s", r.s, 0.0, 1.0);
        check("lc_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.5471921847364388,
            e23: -1.7176212159987432,
            e31: -0.13675995481605732,
            e12: 0.44637676759135914,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "s", r.s, 0.0, 1.0);
        check("lc_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_line", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_line", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_line", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_line", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.2893390631038441,
            e032: 0.9160979988473156,
            e013: -0.0887155837039895,
            e021: 0.6294057923857008,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("lc_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2580148407474071,
            e23: -1.437570625458676,
            e31: 0.813181321924841,
            e12: 1.6856881531305172,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_point", "e032", r.e032, 0.0, 1.0);
        check("lc_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.21152764683035868,
            e013: 0.48731646156917413,
            e021: -1.2227404040564929,
        };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.4155848566618901,
            e23: -1.1953221996967,
            e31: -1.6396625869769192,
            e12: 1.4966390138510857,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.233990233304161,
            e23: 0.6947519030272836,
            e31: 0.3186312665604163,
            e12: -1.1489898004831733,
        };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.20870858831386732,
            e23: -0.796028147440855,
            e31: 0.12972788564176857,
            e12: -1.9378117188476929,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.14055085262668,
            e01: -0.3189238281650542,
            e02: 1.1185939123522957,
            e03: -0.06668590595983775,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1438020110553664,
            e23: 1.214440855575709,
            e31: -0.32636300895709447,
            e12: -1.6129324251229544,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.39582090561837546,
            e23: 1.003413899845045,
            e31: -0.39957893614926177,
            e12: 1.333266679767459,
            e01: 0.8033827527177774,
            e02: 1.5094242560525737,
            e03: 0.1506520870045268,
            e0123: -0.36553991069822434,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.41644448718790317,
            e23: -0.06379970429593111,
            e31: 1.472335575151924,
            e12: -0.8230658873457211,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_plane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.2901100578450948,
            e1: -1.1854420200870555,
            e2: -1.1932516910562418,
            e3: 0.13116160009755434,
        };
        let r = lib::lc_translator_plane(a0, a1);
        check("lc_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_translator_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.028288223251164143,
            e01: 0.9063107844031171,
            e02: 0.42109487215091235,
            e03: -0.5968131127043522,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::lc_translator_plane(a0, a1);
        check("lc_translator_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_translator_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 0.8242767121368613,
            e31: -0.3330384429898435,
            e12: -0.6660579919859783,
            e01: 0.22139521479948285,
            e02: 0.3433949529965018,
            e03: -1.462994061958717,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_line", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_line", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_line", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_line", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.210161297803114,
            e01: 0.970139600586284,
            e02: -0.4636940762340334,
            e03: 0.20182928181134516,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_line", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_line", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_line", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_line", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_line", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.09349831945918775,
            e032: -2.448496037753373,
            e013: -0.46486159894633844,
            e021: 1.0623663320929322,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e123", r.e123, 0.0, 1.0);
        check("lc_translator_point", "e032", r.e032, 0.0, 1.0);
        check("lc_translator_point", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7638325529853376,
            e01: -2.0804420445824134,
            e02: -0.03165660367133652,
            e03: 0.4760670773217467,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e123", r.e123, 0.0, 1.0);
        check("lc_translator_point", "e032", r.e032, 0.0, 1.0);
        check("lc_translator_point", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: 1.0330245832445768,
            e013: -0.3458362295481394,
            e021: 1.4934380732531745,
        };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.4104637718272035,
            e01: 0.21136643771572966,
            e02: 1.047529509526719,
            e03: 0.1596061594858653,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_translator_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_rotor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.47803004400386906,
            e23: 1.3967064338506514,
            e31: 1.1742107241926683,
            e12: -0.043212940839383616,
        };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.10335143324163089,
            e01: -0.5781254744269334,
            e02: 0.5610597075722398,
            e03: 0.22549945026368926,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.2379337685507297,
            e01: -0.13632904326768233,
            e02: -1.3032616710732172,
            e03: 0.8298786879455177,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.13315662338958834,
            e01: 1.033195866882996,
            e02: -0.943529631810426,
            e03: 0.3269608979305642,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_motor_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.0520979125200856,
            e23: -0.5567755988283576,
            e31: -1.5287233906413356,
            e12: -0.059913000575637844,
            e01: -0.26460803535883454,
            e02: -0.009950686310865526,
            e03: -1.3356114914217643,
            e0123: 0.14616168519670872,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.8307701357164106,
            e01: 0.8940817891220629,
            e02: 0.0538647913201606,
            e03: -1.9310206582477372,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.15501653099583892,
            e1: -0.6362379766041155,
            e2: -1.4005460348620726,
            e3: -0.9300472647382408,
        };
        let r = lib::lc_motor_plane(a0, a1);
        check("lc_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.5100270680917658,
            e23: -2.1262750910276482,
            e31: -0.3200870159985335,
            e12: -0.3572178534537681,
            e01: -1.611935200254268,
            e02: -0.795997352765184,
            e03: 1.6613095032763356,
            e0123: 2.43590001118381,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::lc_motor_plane(a0, a1);
        check("lc_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.36804129067744507,
            e31: -2.8195335189767055,
            e12: -0.48525086070344253,
            e01: 1.211918163246113,
            e02: 1.381483778598815,
            e03: 2.0821604181692477,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "s", r.s, 0.0, 1.0);
        check("lc_motor_line", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_line", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_line", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_line", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_line", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_line", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5835686490076353,
            e23: 0.3148086301877485,
            e31: -0.7165075846559182,
            e12: 0.8382489393504294,
            e01: 0.32746533914541126,
            e02: 0.7898588482348071,
            e03: 1.2452236320898056,
            e0123: 0.5855852832115523,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "s", r.s, 0.0, 1.0);
        check("lc_motor_line", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_line", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_line", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_line", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_line", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_line", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_line", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.7813146752536446,
            e032: -0.1540827422752168,
            e013: 0.6163403768360857,
            e021: 0.3998802947414885,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_point", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_point", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_point", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_point", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_point", "e032", r.e032, 0.0, 1.0);
        check("lc_motor_point", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.9301819005953013,
            e23: -1.4593888445026282,
            e31: -0.8059298261975808,
            e12: -0.016628452914381985,
            e01: -0.9105080963062847,
            e02: 0.7490603497604191,
            e03: -0.774951636999134,
            e0123: -0.1283103040533552,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_point", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_point", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_point", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_point", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_point", "e032", r.e032, 0.0, 1.0);
        check("lc_motor_point", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.8522146791257802,
            e013: -0.05640258766234995,
            e021: -0.13340458485621412,
        };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5072992652277534,
            e23: -0.09278409422977518,
            e31: -0.08820604165098682,
            e12: 0.9829593440833626,
            e01: 0.3184423677374248,
            e02: -0.48733752685127374,
            e03: 0.6967409064424668,
            e0123: -0.5938381906364759,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_direction", "e032", r.e032, 0.0, 1.0);
        check("lc_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.594342546296587,
            e23: -0.1208794207478041,
            e31: -0.7807976717860522,
            e12: 0.42342870699820423,
        };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5492954560383618,
            e23: -0.8684449228867266,
            e31: 1.9193177750095134,
            e12: 0.268391063719782,
            e01: 0.8313521806256644,
            e02: 0.745449317925495,
            e03: -0.290262779342182,
            e0123: 2.207884562595566,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_rotor", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.4656120372866839,
            e01: -2.1115129871918756,
            e02: -2.041968704969299,
            e03: 2.0365920269205593,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_translator", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.11441303273010674,
            e23: -0.20944452899002647,
            e31: 0.2637690480006494,
            e12: 1.4650172913565136,
            e01: 0.499206769602184,
            e02: -1.8627090311342547,
            e03: 0.9928243840681864,
            e0123: -1.1894309143911033,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_translator", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.0735664674101135,
            e23: -0.1932104012731074,
            e31: -0.6804803970468255,
            e12: 0.565355061169231,
            e01: -0.7339432341538518,
            e02: 2.261111762850483,
            e03: -0.2702506910419415,
            e0123: 0.4629460700677003,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.26565886281745615,
            e23: 0.2644379906708179,
            e31: -0.10071435737814244,
            e12: 0.1713957905579878,
            e01: 0.2881660190046858,
            e02: -0.3399156409884164,
            e03: 1.0389418681775788,
            e0123: -0.03493433275513896,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_motor", "e31", r.e31, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_motor", "e0123", r.e0123, 0.0, 1.0);
    }
}

#[test]
fn motor_on_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: 1.7088976859004992,
            e1: -1.0175783019513907,
            e2: 1.733102272225987,
            e3: -1.482017633897583,
        };
        let r = lib::motor_on_plane(a0, a1);
        check("motor_on_plane", "e0", r.e0, 1.7088976859, 1.733102272226);
        check(
            "motor_on_plane",
            "e1",
            r.e1,
            -1.017578301951,
            1.733102272226,
        );
        check("motor_on_plane", "e2", r.e2, 1.733102272226, 1.733102272226);
        check(
            "motor_on_plane",
            "e3",
            r.e3,
            -1.482017633898,
            1.733102272226,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.28421081747275745,
            e02: -0.7298324336236537,
            e03: -0.3055854661625163,
            e0123: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.10616867753512003,
            e1: -1.918057968067565,
            e2: 2.511215894811923,
            e3: -0.6522909864586003,
        };
        let r = lib::motor_on_plane(a0, a1);
        check(
            "motor_on_plane",
            "e0",
            r.e0,
            -4.250969293983,
            4.250969293983,
        );
        check(
            "motor_on_plane",
            "e1",
            r.e1,
            -1.918057968068,
            4.250969293983,
        );
        check("motor_on_plane", "e2", r.e2, 2.511215894812, 4.250969293983);
        check(
            "motor_on_plane",
            "e3",
            r.e3,
            -0.6522909864586,
            4.250969293983,
        );
    }
}

#[test]
fn motor_on_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.1604040111633844,
            e31: 1.1288003577104853,
            e12: 0.8452223387505121,
            e01: -0.2738598609603774,
            e02: 0.0013262726321695518,
            e03: 0.6412682236662476,
        };
        let r = lib::motor_on_line(a0, a1);
        check(
            "motor_on_line",
            "e23",
            r.e23,
            -1.160404011163,
            1.160404011163,
        );
        check("motor_on_line", "e31", r.e31, 1.12880035771, 1.160404011163);
        check(
            "motor_on_line",
            "e12",
            r.e12,
            0.8452223387505,
            1.160404011163,
        );
        check(
            "motor_on_line",
            "e01",
            r.e01,
            -0.2738598609604,
            1.160404011163,
        );
        check(
            "motor_on_line",
            "e02",
            r.e02,
            0.00132627263217,
            1.160404011163,
        );
        check(
            "motor_on_line",
            "e03",
            r.e03,
            0.6412682236662,
            1.160404011163,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: -0.9222245563048217,
            e02: 0.23020111685422603,
            e03: -0.5633366412662848,
            e0123: 0.0,
        };
        let a1 = lib::Line {
            e23: -1.470687672864796,
            e31: -0.572656108052475,
            e12: -0.4192746188757937,
            e01: -0.5390855295658166,
            e02: 0.26844199237911537,
            e03: -0.5719002049142673,
        };
        let r = lib::motor_on_line(a0, a1);
        check(
            "motor_on_line",
            "e23",
            r.e23,
            -1.470687672865,
            2.305243144917,
        );
        check(
            "motor_on_line",
            "e31",
            r.e31,
            -0.5726561080525,
            2.305243144917,
        );
        check(
            "motor_on_line",
            "e12",
            r.e12,
            -0.4192746188758,
            2.305243144917,
        );
        check(
            "motor_on_line",
            "e01",
            r.e01,
            0.2991457785237,
            2.305243144917,
        );
        check(
            "motor_on_line",
            "e02",
            r.e02,
            -0.6152118168624,
            2.305243144917,
        );
        check(
            "motor_on_line",
            "e03",
            r.e03,
            -2.305243144917,
            2.305243144917,
        );
    }
}

#[test]
fn motor_on_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.6692872701019664,
            e032: 0.1174306524636018,
            e013: 0.3930076932968653,
            e021: 0.40773927814152405,
        };
        let r = lib::motor_on_point(a0, a1);
        check("motor_on_point", "e123", r.e123, 0.669287270102, 1.0);
        check("motor_on_point", "e032", r.e032, 0.1174306524636, 1.0);
        check("motor_on_point", "e013", r.e013, 0.3930076932969, 1.0);
        check("motor_on_point", "e021", r.e021, 0.4077392781415, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.11980227129179269,
            e02: -0.044091228541283514,
            e03: 0.09250514702324703,
            e0123: 0.0,
        };
        let a1 = lib::Point {
            e123: 1.0885711707176284,
            e032: 0.1635492779219221,
            e013: -0.9462193289525976,
            e021: 0.17668219588769998,
        };
        let r = lib::motor_on_point(a0, a1);
        check(
            "motor_on_point",
            "e123",
            r.e123,
            1.088571170718,
            1.088571170718,
        );
        check(
            "motor_on_point",
            "e032",
            r.e032,
            -0.09727731950755,
            1.088571170718,
        );
        check(
            "motor_on_point",
            "e013",
            r.e013,
            -0.8502264484095,
            1.088571170718,
        );
        check(
            "motor_on_point",
            "e021",
            r.e021,
            -0.0247146764973,
            1.088571170718,
        );
    }
}

#[test]
fn motor_on_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: -0.7384373093023561,
            e013: -1.466223170373319,
            e021: -0.24085828166379547,
        };
        let r = lib::motor_on_direction(a0, a1);
        check(
            "motor_on_direction",
            "e032",
            r.e032,
            -0.7384373093024,
            1.466223170373,
        );
        check(
            "motor_on_direction",
            "e013",
            r.e013,
            -1.466223170373,
            1.466223170373,
        );
        check(
            "motor_on_direction",
            "e021",
            r.e021,
            -0.2408582816638,
            1.466223170373,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
            e01: 0.6665991757294857,
            e02: 1.2487567142583205,
            e03: 0.41681059929104725,
            e0123: 0.0,
        };
        let a1 = lib::Direction {
            e032: -2.0870192880825655,
            e013: -0.4377001336714667,
            e021: 0.751134634661872,
        };
        let r = lib::motor_on_direction(a0, a1);
        check(
            "motor_on_direction",
            "e032",
            r.e032,
            -2.087019288083,
            2.087019288083,
        );
        check(
            "motor_on_direction",
            "e013",
            r.e013,
            -0.4377001336715,
            2.087019288083,
        );
        check(
            "motor_on_direction",
            "e021",
            r.e021,
            0.7511346346619,
            2.087019288083,
        );
    }
}

#[test]
fn rotor_on_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Plane {
            e0: 0.3555945014462427,
            e1: -0.15215511829869252,
            e2: -0.09537229917073221,
            e3: 0.44377463408848644,
        };
        let r = lib::rotor_on_plane(a0, a1);
        check("rotor_on_plane", "e0", r.e0, 0.3555945014462, 1.0);
        check("rotor_on_plane", "e1", r.e1, -0.1521551182987, 1.0);
        check("rotor_on_plane", "e2", r.e2, -0.09537229917073, 1.0);
        check("rotor_on_plane", "e3", r.e3, 0.4437746340885, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.6828743187952951,
            e23: -0.1268561208417998,
            e31: -0.1651963456669302,
            e12: 0.700214507642568,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::rotor_on_plane(a0, a1);
        check("rotor_on_plane", "e0", r.e0, 0.0, 1.0);
        check("rotor_on_plane", "e1", r.e1, 0.0, 1.0);
        check("rotor_on_plane", "e2", r.e2, 0.0, 1.0);
        check("rotor_on_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Line {
            e23: -0.42440447290244904,
            e31: -1.150726416832608,
            e12: 0.0479825716242575,
            e01: 0.5365900707440873,
            e02: -0.06787732748200007,
            e03: -0.3520531169546341,
        };
        let r = lib::rotor_on_line(a0, a1);
        check(
            "rotor_on_line",
            "e23",
            r.e23,
            -0.4244044729024,
            1.150726416833,
        );
        check(
            "rotor_on_line",
            "e31",
            r.e31,
            -1.150726416833,
            1.150726416833,
        );
        check(
            "rotor_on_line",
            "e12",
            r.e12,
            0.04798257162426,
            1.150726416833,
        );
        check(
            "rotor_on_line",
            "e01",
            r.e01,
            0.5365900707441,
            1.150726416833,
        );
        check(
            "rotor_on_line",
            "e02",
            r.e02,
            -0.067877327482,
            1.150726416833,
        );
        check(
            "rotor_on_line",
            "e03",
            r.e03,
            -0.3520531169546,
            1.150726416833,
        );
    }
    {
        let a0 = lib::Rotor {
            s: 0.5836264975923192,
            e23: 0.6649471439199971,
            e31: 0.44150841996413176,
            e12: -0.14931752141506438,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::rotor_on_line(a0, a1);
        check("rotor_on_line", "e23", r.e23, 0.0, 1.0);
        check("rotor_on_line", "e31", r.e31, 0.0, 1.0);
        check("rotor_on_line", "e12", r.e12, 0.0, 1.0);
        check("rotor_on_line", "e01", r.e01, 0.0, 1.0);
        check("rotor_on_line", "e02", r.e02, 0.0, 1.0);
        check("rotor_on_line", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Point {
            e123: -0.5669944357112755,
            e032: -0.13717517387211323,
            e013: 0.008968128046947717,
            e021: -0.2209074753934687,
        };
        let r = lib::rotor_on_point(a0, a1);
        check("rotor_on_point", "e123", r.e123, -0.5669944357113, 1.0);
        check("rotor_on_point", "e032", r.e032, -0.1371751738721, 1.0);
        check("rotor_on_point", "e013", r.e013, 0.008968128046948, 1.0);
        check("rotor_on_point", "e021", r.e021, -0.2209074753935, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.9063446544407884,
            e23: -0.0819955633122229,
            e31: 0.2953344737884998,
            e12: 0.290849864287039,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::rotor_on_point(a0, a1);
        check("rotor_on_point", "e123", r.e123, 0.0, 1.0);
        check("rotor_on_point", "e032", r.e032, 0.0, 1.0);
        check("rotor_on_point", "e013", r.e013, 0.0, 1.0);
        check("rotor_on_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e23: 0.0,
            e31: -0.0,
            e12: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.25384204590626264,
            e013: -1.32122922395617,
            e021: -0.005942458715523904,
        };
        let r = lib::rotor_on_direction(a0, a1);
        check(
            "rotor_on_direction",
            "e032",
            r.e032,
            0.2538420459063,
            1.321229223956,
        );
        check(
            "rotor_on_direction",
            "e013",
            r.e013,
            -1.321229223956,
            1.321229223956,
        );
        check(
            "rotor_on_direction",
            "e021",
            r.e021,
            -0.005942458715524,
            1.321229223956,
        );
    }
    {
        let a0 = lib::Rotor {
            s: 0.2710508803090471,
            e23: 0.5627380573096316,
            e31: -0.16382361020151986,
            e12: 0.763556889746674,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::rotor_on_direction(a0, a1);
        check("rotor_on_direction", "e032", r.e032, 0.0, 1.0);
        check("rotor_on_direction", "e013", r.e013, 0.0, 1.0);
        check("rotor_on_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn translator_on_plane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Plane {
            e0: -1.2522695007205542,
            e1: -0.3561796553293321,
            e2: 0.8826861552045163,
            e3: -0.1259639486151373,
        };
        let r = lib::translator_on_plane(a0, a1);
        check(
            "translator_on_plane",
            "e0",
            r.e0,
            -1.252269500721,
            1.252269500721,
        );
        check(
            "translator_on_plane",
            "e1",
            r.e1,
            -0.3561796553293,
            1.252269500721,
        );
        check(
            "translator_on_plane",
            "e2",
            r.e2,
            0.8826861552045,
            1.252269500721,
        );
        check(
            "translator_on_plane",
            "e3",
            r.e3,
            -0.1259639486151,
            1.252269500721,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.8556376575492711,
            e02: 0.7463278998867023,
            e03: 0.41356050620019724,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::translator_on_plane(a0, a1);
        check("translator_on_plane", "e0", r.e0, 0.0, 1.0);
        check("translator_on_plane", "e1", r.e1, 0.0, 1.0);
        check("translator_on_plane", "e2", r.e2, 0.0, 1.0);
        check("translator_on_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn translator_on_line_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Line {
            e23: 1.5588691110189217,
            e31: -0.4087361279829842,
            e12: -0.05979771025868859,
            e01: 1.2522183300570753,
            e02: -0.13729468835084588,
            e03: -0.5670383483153145,
        };
        let r = lib::translator_on_line(a0, a1);
        check(
            "translator_on_line",
            "e23",
            r.e23,
            1.558869111019,
            1.558869111019,
        );
        check(
            "translator_on_line",
            "e31",
            r.e31,
            -0.408736127983,
            1.558869111019,
        );
        check(
            "translator_on_line",
            "e12",
            r.e12,
            -0.05979771025869,
            1.558869111019,
        );
        check(
            "translator_on_line",
            "e01",
            r.e01,
            1.252218330057,
            1.558869111019,
        );
        check(
            "translator_on_line",
            "e02",
            r.e02,
            -0.1372946883508,
            1.558869111019,
        );
        check(
            "translator_on_line",
            "e03",
            r.e03,
            -0.5670383483153,
            1.558869111019,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -2.037239832539025,
            e02: 1.820177011474455,
            e03: -1.110508210371185,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::translator_on_line(a0, a1);
        check("translator_on_line", "e23", r.e23, 0.0, 1.0);
        check("translator_on_line", "e31", r.e31, 0.0, 1.0);
        check("translator_on_line", "e12", r.e12, 0.0, 1.0);
        check("translator_on_line", "e01", r.e01, 0.0, 1.0);
        check("translator_on_line", "e02", r.e02, 0.0, 1.0);
        check("translator_on_line", "e03", r.e03, 0.0, 1.0);
    }
}

#[test]
fn translator_on_point_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Point {
            e123: 0.5416132044255559,
            e032: -1.5763589055253342,
            e013: -1.2632345803797211,
            e021: -0.7770220785864134,
        };
        let r = lib::translator_on_point(a0, a1);
        check(
            "translator_on_point",
            "e123",
            r.e123,
            0.5416132044256,
            1.576358905525,
        );
        check(
            "translator_on_point",
            "e032",
            r.e032,
            -1.576358905525,
            1.576358905525,
        );
        check(
            "translator_on_point",
            "e013",
            r.e013,
            -1.26323458038,
            1.576358905525,
        );
        check(
            "translator_on_point",
            "e021",
            r.e021,
            -0.7770220785864,
            1.576358905525,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -1.6558555390911895,
            e02: -0.08971913033912979,
            e03: 0.7645057748216035,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::translator_on_point(a0, a1);
        check("translator_on_point", "e123", r.e123, 0.0, 1.0);
        check("translator_on_point", "e032", r.e032, 0.0, 1.0);
        check("translator_on_point", "e013", r.e013, 0.0, 1.0);
        check("translator_on_point", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn translator_on_direction_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let a1 = lib::Direction {
            e032: 0.5814054438095418,
            e013: 0.6658945224692836,
            e021: -1.027889352318113,
        };
        let r = lib::translator_on_direction(a0, a1);
        check(
            "translator_on_direction",
            "e032",
            r.e032,
            0.5814054438095,
            1.027889352318,
        );
        check(
            "translator_on_direction",
            "e013",
            r.e013,
            0.6658945224693,
            1.027889352318,
        );
        check(
            "translator_on_direction",
            "e021",
            r.e021,
            -1.027889352318,
            1.027889352318,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -0.787004633663861,
            e02: -1.035590382995898,
            e03: -0.5968683302268676,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::translator_on_direction(a0, a1);
        check("translator_on_direction", "e032", r.e032, 0.0, 1.0);
        check("translator_on_direction", "e013", r.e013, 0.0, 1.0);
        check("translator_on_direction", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn plane_on_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.3500537974213976,
            e1: 0.41609686709539456,
            e2: 0.9088958413719974,
            e3: 0.027780329913201198,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::plane_on_plane(a0, a1);
        check("plane_on_plane", "e0", r.e0, 0.0, 1.0);
        check("plane_on_plane", "e1", r.e1, 0.0, 1.0);
        check("plane_on_plane", "e2", r.e2, 0.0, 1.0);
        check("plane_on_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.5039312239275141,
            e1: 0.9108882041138462,
            e2: 0.40983163004666584,
            e3: -0.0481737959843849,
        };
        let a1 = lib::Plane {
            e0: -0.40767717322264607,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::plane_on_plane(a0, a1);
        check("plane_on_plane", "e0", r.e0, -0.4076771732226, 1.0);
        check("plane_on_plane", "e1", r.e1, 0.0, 1.0);
        check("plane_on_plane", "e2", r.e2, 0.0, 1.0);
        check("plane_on_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn plane_on_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: -0.0891954474402725,
            e1: -0.6841831166562524,
            e2: 0.6824375493528229,
            e3: 0.25724007097621976,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::plane_on_line(a0, a1);
        check("plane_on_line", "e23", r.e23, 0.0, 1.0);
        check("plane_on_line", "e31", r.e31, 0.0, 1.0);
        check("plane_on_line", "e12", r.e12, 0.0, 1.0);
        check("plane_on_line", "e01", r.e01, 0.0, 1.0);
        check("plane_on_line", "e02", r.e02, 0.0, 1.0);
        check("plane_on_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.5083312534389365,
            e1: -0.11002548715317102,
            e2: -0.9422429580952401,
            e3: -0.3163425360216975,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.3358105415504907,
            e02: 0.052198695797823644,
            e03: -0.18103252578917312,
        };
        let r = lib::plane_on_line(a0, a1);
        check("plane_on_line", "e23", r.e23, 0.0, 1.0);
        check("plane_on_line", "e31", r.e31, 0.0, 1.0);
        check("plane_on_line", "e12", r.e12, 0.0, 1.0);
        check("plane_on_line", "e01", r.e01, 0.3294591478612, 1.0);
        check("plane_on_line", "e02", r.e02, -0.002193755739301, 1.0);
        check("plane_on_line", "e03", r.e03, -0.1992938944859, 1.0);
    }
}

#[test]
fn plane_on_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: -0.575064739557953,
            e1: 0.31288584669525543,
            e2: 0.3553454060518883,
            e3: -0.8808133112842993,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::plane_on_point(a0, a1);
        check("plane_on_point", "e123", r.e123, 0.0, 1.0);
        check("plane_on_point", "e032", r.e032, 0.0, 1.0);
        check("plane_on_point", "e013", r.e013, 0.0, 1.0);
        check("plane_on_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.12572615173973692,
            e1: 0.6964180681624559,
            e2: -0.3064668426984144,
            e3: 0.6489067334088453,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: -1.5735934559300546,
            e013: -0.5943851332647773,
            e021: -0.9402807874781534,
        };
        let r = lib::plane_on_point(a0, a1);
        check("plane_on_point", "e123", r.e123, 0.0, 1.528418909919);
        check(
            "plane_on_point",
            "e032",
            r.e032,
            -0.5489134769847,
            1.528418909919,
        );
        check(
            "plane_on_point",
            "e013",
            r.e013,
            1.528418909919,
            1.528418909919,
        );
        check(
            "plane_on_point",
            "e021",
            r.e021,
            -1.03742355915,
            1.528418909919,
        );
    }
}

#[test]
fn plane_on_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: -1.6923255395636398,
            e1: -0.5960628001681115,
            e2: 0.2511257069142141,
            e3: 0.762656552835276,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::plane_on_direction(a0, a1);
        check("plane_on_direction", "e032", r.e032, 0.0, 1.0);
        check("plane_on_direction", "e013", r.e013, 0.0, 1.0);
        check("plane_on_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 307.4673119338045,
            e1: 0.3591455767839933,
            e2: -0.8207787316784864,
            e3: 0.44422598787188045,
        };
        let a1 = lib::Direction {
            e032: -864.774255482868,
            e013: 838.9444463894505,
            e021: 1615.0444723249752,
        };
        let r = lib::plane_on_direction(a0, a1);
        check(
            "plane_on_direction",
            "e032",
            r.e032,
            662.4152021204,
            1865.341722787,
        );
        check(
            "plane_on_direction",
            "e013",
            r.e013,
            -376.4801480685,
            1865.341722787,
        );
        check(
            "plane_on_direction",
            "e021",
            r.e021,
            -1865.341722787,
            1865.341722787,
        );
    }
}

#[test]
fn point_on_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -1.3968149741290319,
            e013: 1.025716703925345,
            e021: 1.3342098361335801,
        };
        let a1 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::point_on_plane(a0, a1);
        check("point_on_plane", "e0", r.e0, 0.0, 1.0);
        check("point_on_plane", "e1", r.e1, 0.0, 1.0);
        check("point_on_plane", "e2", r.e2, 0.0, 1.0);
        check("point_on_plane", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 0.53114899177366,
            e013: -0.4647079944764606,
            e021: 1.0283545444100106,
        };
        let a1 = lib::Plane {
            e0: -0.8574035431208666,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::point_on_plane(a0, a1);
        check("point_on_plane", "e0", r.e0, -0.8574035431209, 1.0);
        check("point_on_plane", "e1", r.e1, 0.0, 1.0);
        check("point_on_plane", "e2", r.e2, 0.0, 1.0);
        check("point_on_plane", "e3", r.e3, 0.0, 1.0);
    }
}

#[test]
fn point_on_line_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -0.9185778869107654,
            e013: 0.4346011561992976,
            e021: 0.7626823755767167,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::point_on_line(a0, a1);
        check("point_on_line", "e23", r.e23, 0.0, 1.0);
        check("point_on_line", "e31", r.e31, 0.0, 1.0);
        check("point_on_line", "e12", r.e12, 0.0, 1.0);
        check("point_on_line", "e01", r.e01, 0.0, 1.0);
        check("point_on_line", "e02", r.e02, 0.0, 1.0);
        check("point_on_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: -1.3617493625574304,
            e013: -0.6150208167211315,
            e021: 0.8402117668426736,
        };
        let a1 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.5692691780717731,
            e02: 1.0961830694444066,
            e03: -2.3774904465659765,
        };
        let r = lib::point_on_line(a0, a1);
        check("point_on_line", "e23", r.e23, 0.0, 2.377490446566);
        check("point_on_line", "e31", r.e31, 0.0, 2.377490446566);
        check("point_on_line", "e12", r.e12, 0.0, 2.377490446566);
        check(
            "point_on_line",
            "e01",
            r.e01,
            -0.5692691780718,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e02",
            r.e02,
            -1.096183069444,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e03",
            r.e03,
            2.377490446566,
            2.377490446566,
        );
    }
}

#[test]
fn point_on_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 0.2191199164905025,
            e013: 0.7109038540341581,
            e021: 1.3209054064016723,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::point_on_point(a0, a1);
        check("point_on_point", "e123", r.e123, 0.0, 1.0);
        check("point_on_point", "e032", r.e032, 0.0, 1.0);
        check("point_on_point", "e013", r.e013, 0.0, 1.0);
        check("point_on_point", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 0.01452229134335732,
            e013: -0.7602667708318467,
            e021: -1.1879625051238107,
        };
        let a1 = lib::Point {
            e123: 0.0,
            e032: 1.2429740301676495,
            e013: -1.6193193022702412,
            e021: -1.8329459340100573,
        };
        let r = lib::point_on_point(a0, a1);
        check("point_on_point", "e123", r.e123, 0.0, 1.83294593401);
        check(
            "point_on_point",
            "e032",
            r.e032,
            1.242974030168,
            1.83294593401,
        );
        check(
            "point_on_point",
            "e013",
            r.e013,
            -1.61931930227,
            1.83294593401,
        );
        check(
            "point_on_point",
            "e021",
            r.e021,
            -1.83294593401,
            1.83294593401,
        );
    }
}

#[test]
fn point_on_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 1.9648200643345477,
            e013: -0.7490695243463039,
            e021: 1.111775432600386,
        };
        let a1 = lib::Direction {
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::point_on_direction(a0, a1);
        check("point_on_direction", "e032", r.e032, 0.0, 1.0);
        check("point_on_direction", "e013", r.e013, 0.0, 1.0);
        check("point_on_direction", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 1.0,
            e032: 1537.5330030626803,
            e013: 1044.4327310973135,
            e021: -7.511417664790814,
        };
        let a1 = lib::Direction {
            e032: -1472.238208292749,
            e013: 41.74500547160509,
            e021: -33.529825365417274,
        };
        let r = lib::point_on_direction(a0, a1);
        check(
            "point_on_direction",
            "e032",
            r.e032,
            -1472.238208293,
            1472.238208293,
        );
        check(
            "point_on_direction",
            "e013",
            r.e013,
            41.74500547161,
            1472.238208293,
        );
        check(
            "point_on_direction",
            "e021",
            r.e021,
            -33.52982536542,
            1472.238208293,
        );
    }
}

#[test]
fn norm_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::norm_plane(a0);
        check("norm_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.05678836697522122,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::norm_plane(a0);
        check("norm_plane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.32589625634187663,
            e02: -0.5084095090616287,
            e03: 0.263651909755868,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::norm_point(a0);
        check("norm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.2313713970563902,
            e013: -0.5356970232426144,
            e021: 1.3660701104613313,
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
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -589.7172769506058,
            e23: 179.10809901701384,
            e31: 626.7348099331831,
            e12: -184.9333678474556,
            e01: 1211.9960460761433,
            e02: -90.8386694595556,
            e03: -1129.1334067236726,
            e0123: -1065.8870122058493,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 898.2444268644, 898.2444268644);
    }
}

#[test]
fn norm_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 86.82310687384226,
            e23: -373.48278264584974,
            e31: -1276.850728765209,
            e12: -582.3020161288923,
        };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 1454.8027572, 1454.8027572);
    }
}

#[test]
fn norm_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::norm_translator(a0);
        check("norm_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 425.0727875560445,
            e01: 219.72738715260408,
            e02: 633.1006751815302,
            e03: 768.9538376096065,
        };
        let r = lib::norm_translator(a0);
        check("norm_translator", "s", r, 425.072787556, 425.072787556);
    }
}

#[test]
fn vnorm_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::vnorm_plane(a0);
        check("vnorm_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: -0.8223703648386615,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::vnorm_plane(a0);
        check("vnorm_plane", "s", r, 0.8223703648387, 1.0);
    }
}

#[test]
fn vnorm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -0.4008749250940391,
            e02: 0.22431075730320782,
            e03: -0.5238818313733813,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 0.696755476946, 1.0);
    }
}

#[test]
fn vnorm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: -0.19868922477729462,
            e013: 0.11671052566739444,
            e021: 1.2603250659802476,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 1.281217400281, 1.281217400281);
    }
}

#[test]
fn vnorm_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 177.3453410747958,
            e23: 507.3791906288607,
            e31: -258.0218204312891,
            e12: 1531.8861617102218,
            e01: -1310.6147760637243,
            e02: 1560.734287568733,
            e03: -652.8027239260241,
            e0123: -1250.8842867693238,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 2478.80324005, 2478.80324005);
    }
}

#[test]
fn vnorm_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::vnorm_translator(a0);
        check("vnorm_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -30.822333989007063,
            e01: -209.67031387874528,
            e02: -437.30411575416775,
            e03: -458.33767832967874,
        };
        let r = lib::vnorm_translator(a0);
        check("vnorm_translator", "s", r, 667.2855142697, 667.2855142697);
    }
}

#[test]
fn hodge_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::hodge_plane(a0);
        check("hodge_plane", "e123", r.e123, 0.0, 1.0);
        check("hodge_plane", "e032", r.e032, 0.0, 1.0);
        check("hodge_plane", "e013", r.e013, 0.0, 1.0);
        check("hodge_plane", "e021", r.e021, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.6897256023854529,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
        };
        let r = lib::hodge_plane(a0);
        check("hodge_plane", "e123", r.e123, 0.6897256023855, 1.0);
        check("hodge_plane", "e032", r.e032, 0.0, 1.0);
        check("hodge_plane", "e013", r.e013, 0.0, 1.0);
        check("hodge_plane", "e021", r.e021, 0.0, 1.0);
    }
}

#[test]
fn hodge_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e23", r.e23, 0.0, 1.0);
        check("hodge_line", "e31", r.e31, 0.0, 1.0);
        check("hodge_line", "e12", r.e12, 0.0, 1.0);
        check("hodge_line", "e01", r.e01, 0.0, 1.0);
        check("hodge_line", "e02", r.e02, 0.0, 1.0);
        check("hodge_line", "e03", r.e03, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: -1.6395313823646136,
            e02: 0.41489582152077303,
            e03: -2.0109746428055173,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e23", r.e23, -1.639531382365, 2.010974642806);
        check("hodge_line", "e31", r.e31, 0.4148958215208, 2.010974642806);
        check("hodge_line", "e12", r.e12, -2.010974642806, 2.010974642806);
        check("hodge_line", "e01", r.e01, 0.0, 2.010974642806);
        check("hodge_line", "e02", r.e02, 0.0, 2.010974642806);
        check("hodge_line", "e03", r.e03, 0.0, 2.010974642806);
    }
}

#[test]
fn hodge_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 0.0,
            e013: 0.0,
            e021: 0.0,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 1.0);
        check("hodge_point", "e1", r.e1, 0.0, 1.0);
        check("hodge_point", "e2", r.e2, 0.0, 1.0);
        check("hodge_point", "e3", r.e3, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0,
            e032: 1.7906579279855321,
            e013: -2.1139119413381096,
            e021: -0.701292857792144,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 2.113911941338);
        check("hodge_point", "e1", r.e1, -1.790657927986, 2.113911941338);
        check("hodge_point", "e2", r.e2, 2.113911941338, 2.113911941338);
        check("hodge_point", "e3", r.e3, 0.7012928577921, 2.113911941338);
    }
}

#[test]
fn hodge_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e0123: 0.0,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "s", r.s, 0.0, 1.0);
        check("hodge_motor", "e23", r.e23, 0.0, 1.0);
        check("hodge_motor", "e31", r.e31, 0.0, 1.0);
        check("hodge_motor", "e12", r.e12, 0.0, 1.0);
        check("hodge_motor", "e01", r.e01, 0.0, 1.0);
        check("hodge_motor", "e02", r.e02, 0.0, 1.0);
        check("hodge_motor", "e03", r.e03, 0.0, 1.0);
        check("hodge_motor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2177.981525473804,
            e23: -125.1932827320297,
            e31: -1001.6072106492502,
            e12: -809.1431268150541,
            e01: 349.3563005293478,
            e02: -146.6475783975458,
            e03: -1017.9113960674038,
            e0123: 1886.5057027491368,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "s", r.s, 1886.505702749, 2177.981525474);
        check("hodge_motor", "e23", r.e23, 349.3563005293, 2177.981525474);
        check("hodge_motor", "e31", r.e31, -146.6475783975, 2177.981525474);
        check("hodge_motor", "e12", r.e12, -1017.911396067, 2177.981525474);
        check("hodge_motor", "e01", r.e01, -125.193282732, 2177.981525474);
        check("hodge_motor", "e02", r.e02, -1001.607210649, 2177.981525474);
        check("hodge_motor", "e03", r.e03, -809.1431268151, 2177.981525474);
        check(
            "hodge_motor",
            "e0123",
            r.e0123,
            2177.981525474,
            2177.981525474,
        );
    }
}

#[test]
fn hodge_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e23: 0.0,
            e31: 0.0,
            e12: 0.0,
        };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "s", r.s, 0.0, 1.0);
        check("hodge_rotor", "e23", r.e23, 0.0, 1.0);
        check("hodge_rotor", "e31", r.e31, 0.0, 1.0);
        check("hodge_rotor", "e12", r.e12, 0.0, 1.0);
        check("hodge_rotor", "e01", r.e01, 0.0, 1.0);
        check("hodge_rotor", "e02", r.e02, 0.0, 1.0);
        check("hodge_rotor", "e03", r.e03, 0.0, 1.0);
        check("hodge_rotor", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1264.3368156521244,
            e23: -287.3252839587219,
            e31: 2376.876311146431,
            e12: 112.04392329701801,
        };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "s", r.s, 0.0, 2376.876311146);
        check("hodge_rotor", "e23", r.e23, 0.0, 2376.876311146);
        check("hodge_rotor", "e31", r.e31, 0.0, 2376.876311146);
        check("hodge_rotor", "e12", r.e12, 0.0, 2376.876311146);
        check("hodge_rotor", "e01", r.e01, -287.3252839587, 2376.876311146);
        check("hodge_rotor", "e02", r.e02, 2376.876311146, 2376.876311146);
        check("hodge_rotor", "e03", r.e03, 112.043923297, 2376.876311146);
        check(
            "hodge_rotor",
            "e0123",
            r.e0123,
            -1264.336815652,
            2376.876311146,
        );
    }
}

#[test]
fn hodge_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "s", r.s, 0.0, 1.0);
        check("hodge_translator", "e23", r.e23, 0.0, 1.0);
        check("hodge_translator", "e31", r.e31, 0.0, 1.0);
        check("hodge_translator", "e12", r.e12, 0.0, 1.0);
        check("hodge_translator", "e01", r.e01, 0.0, 1.0);
        check("hodge_translator", "e02", r.e02, 0.0, 1.0);
        check("hodge_translator", "e03", r.e03, 0.0, 1.0);
        check("hodge_translator", "e0123", r.e0123, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -413.97734591801765,
            e01: -87.28379956881253,
            e02: -1133.1964175685691,
            e03: 1278.6099763963873,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "s", r.s, 0.0, 1278.609976396);
        check(
            "hodge_translator",
            "e23",
            r.e23,
            -87.28379956881,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e31",
            r.e31,
            -1133.196417569,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e12",
            r.e12,
            1278.609976396,
            1278.609976396,
        );
        check("hodge_translator", "e01", r.e01, 0.0, 1278.609976396);
        check("hodge_translator", "e02", r.e02, 0.0, 1278.609976396);
        check("hodge_translator", "e03", r.e03, 0.0, 1278.609976396);
        check(
            "hodge_translator",
            "e0123",
            r.e0123,
            -413.977345918,
            1278.609976396,
        );
    }
}

#[test]
fn normalize_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e0: -911.6207976846896,
            e1: -983.7777555368267,
            e2: 1779.5789899151946,
            e3: -105.93155709792244,
        };
        let r = lib::normalize_plane(a0);
        check("normalize_plane", "e0", r.e0, -0.4477160228184, 1.0);
        check("normalize_plane", "e1", r.e1, -0.4831538125993, 1.0);
        check("normalize_plane", "e2", r.e2, 0.8739884277317, 1.0);
        check("normalize_plane", "e3", r.e3, -0.05202520121886, 1.0);
    }
    {
        let a0 = lib::Plane {
            e0: 0.0009319811265809291,
            e1: 0.0001531340136453842,
            e2: -0.0019310245448542502,
            e3: 0.0011849629531688435,
        };
        let r = lib::normalize_plane(a0);
        check("normalize_plane", "e0", r.e0, 0.4104232982266, 1.0);
        check("normalize_plane", "e1", r.e1, 0.0674367378893, 1.0);
        check("normalize_plane", "e2", r.e2, -0.8503793049577, 1.0);
        check("normalize_plane", "e3", r.e3, 0.5218307427534, 1.0);
    }
}

#[test]
fn normalize_line_matches_reference() {
    {
        let a0 = lib::Line {
            e23: 1770.3547102831792,
            e31: -886.9597278328436,
            e12: -914.0088990983428,
            e01: -1561.91695802795,
            e02: 269.49628352969535,
            e03: -206.72459282154438,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e23", r.e23, 0.8117592391775, 1.0);
        check("normalize_line", "e31", r.e31, -0.4066968894225, 1.0);
        check("normalize_line", "e12", r.e12, -0.4190997229108, 1.0);
        check("normalize_line", "e01", r.e01, -0.2357045610162, 1.0);
        check("normalize_line", "e02", r.e02, -0.1171517864722, 1.0);
        check("normalize_line", "e03", r.e03, -0.3428541707799, 1.0);
    }
    {
        let a0 = lib::Line {
            e23: 0.0003161589245982913,
            e31: -0.0005797916963939403,
            e12: -0.002306432083501504,
            e01: -0.00039513770470534973,
            e02: -0.0010372556192517956,
            e03: 0.0003532812374449031,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e23", r.e23, 0.1317815821349, 1.0);
        check("normalize_line", "e31", r.e31, -0.2416691768437, 1.0);
        check("normalize_line", "e12", r.e12, -0.9613686200276, 1.0);
        check("normalize_line", "e01", r.e01, -0.1569547482957, 1.0);
        check("normalize_line", "e02", r.e02, -0.4465562084869, 1.0);
        check("normalize_line", "e03", r.e03, 0.09074055929033, 1.0);
    }
}

#[test]
fn normalize_point_matches_reference() {
    {
        let a0 = lib::Point {
            e123: 2457.5546251435303,
            e032: 2276.3486401381665,
            e013: -418.5256262682632,
            e021: -583.6966026257817,
        };
        let r = lib::normalize_point(a0);
        check("normalize_point", "e123", r.e123, 1.0, 1.0);
        check("normalize_point", "e032", r.e032, 0.9262657345837, 1.0);
        check("normalize_point", "e013", r.e013, -0.1703016575853, 1.0);
        check("normalize_point", "e021", r.e021, -0.2375111408121, 1.0);
    }
    {
        let a0 = lib::Point {
            e123: 0.0004966075268938962,
            e032: 0.0010723792735561931,
            e013: -0.0011568236154102715,
            e021: 0.0008333349975536866,
        };
        let r = lib::normalize_point(a0);
        check("normalize_point", "e123", r.e123, 1.0, 2.329452440332);
        check(
            "normalize_point",
            "e032",
            r.e032,
            2.159410028002,
            2.329452440332,
        );
        check(
            "normalize_point",
            "e013",
            r.e013,
            -2.329452440332,
            2.329452440332,
        );
        check(
            "normalize_point",
            "e021",
            r.e021,
            1.678055511494,
            2.329452440332,
        );
    }
}

#[test]
fn normalize_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1424.5296331691188,
            e23: -844.8922113221552,
            e31: 243.10884669032677,
            e12: -54.70955133021331,
            e01: 2531.951852638321,
            e02: 1062.4452869622144,
            e03: -770.8311312726912,
            e0123: -79.43116571778947,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.8505264531088, 1.201412989563);
        check(
            "normalize_motor",
            "e23",
            r.e23,
            -0.5044494400278,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e31",
            r.e31,
            0.1451500202456,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e12",
            r.e12,
            -0.03266476144869,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e01",
            r.e01,
            1.201412989563,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e02",
            r.e02,
            0.7236291899191,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e03",
            r.e03,
            -0.4803241937053,
            1.201412989563,
        );
        check(
            "normalize_motor",
            "e0123",
            r.e0123,
            -0.5706202802754,
            1.201412989563,
        );
    }
    {
        let a0 = lib::Motor {
            s: 0.001430539578227778,
            e23: -0.0006438298845456142,
            e31: 0.0009309381187503831,
            e12: -8.268173181381997e-05,
            e01: 0.0009584395154764751,
            e02: 0.0005645415901066916,
            e03: 0.0006470301961395183,
            e0123: 0.0012517475346001494,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.7834084729627, 1.0);
        check("normalize_motor", "e23", r.e23, -0.3525814974826, 1.0);
        check("normalize_motor", "e31", r.e31, 0.5098109979848, 1.0);
        check("normalize_motor", "e12", r.e12, -0.04527911722821, 1.0);
        check("normalize_motor", "e01", r.e01, 0.320193115916, 1.0);
        check("normalize_motor", "e02", r.e02, 0.6051131789749, 1.0);
        check("normalize_motor", "e03", r.e03, 0.3280489251936, 1.0);
        check("normalize_motor", "e0123", r.e0123, 0.230716702552, 1.0);
    }
}

#[test]
fn normalize_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 549.2720476169679,
            e23: -345.409064616935,
            e31: -717.7607559610884,
            e12: 184.20450474498276,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, 0.5576670589086, 1.0);
        check("normalize_rotor", "e23", r.e23, -0.3506882573417, 1.0);
        check("normalize_rotor", "e31", r.e31, -0.7287309294427, 1.0);
        check("normalize_rotor", "e12", r.e12, 0.1870198653737, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.00042120391076045077,
            e23: 0.00011594514475845925,
            e31: 0.001448258790232714,
            e12: 0.001588730495421317,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, -0.1920050730209, 1.0);
        check("normalize_rotor", "e23", r.e23, 0.05285339337323, 1.0);
        check("normalize_rotor", "e31", r.e31, 0.6601862605447, 1.0);
        check("normalize_rotor", "e12", r.e12, 0.7242200439999, 1.0);
    }
}

#[test]
fn normalize_translator_matches_reference() {
    {
        let a0 = lib::Translator {
            s: -2790.0884177583057,
            e01: -920.6215900791622,
            e02: 877.4415279291185,
            e03: 1028.1545907170753,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, -1.0, 1.0);
        check("normalize_translator", "e01", r.e01, -0.3299614392933, 1.0);
        check("normalize_translator", "e02", r.e02, 0.314485204965, 1.0);
        check("normalize_translator", "e03", r.e03, 0.3685025120255, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.0007521189879311779,
            e01: -7.304977061068354e-05,
            e02: 8.774640482863728e-05,
            e03: -1.6778107443316476e-05,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, -1.0, 1.0);
        check("normalize_translator", "e01", r.e01, -0.09712528440695, 1.0);
        check("normalize_translator", "e02", r.e02, 0.1166655891377, 1.0);
        check("normalize_translator", "e03", r.e03, -0.02230778335948, 1.0);
    }
}
