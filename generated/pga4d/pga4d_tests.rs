//! pga4d: every kernel on up to 2 input(s) drawn at generation time, checked
//! against the values the reference evaluator (pgagen.reference) gave for them.  Written by
//! pgagen (packages "rust"); run with `cargo test --offline`.
//! A value passes when |got - want| <= 1e-09 + 1e-09 * max(1, max |want|).

#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

use pga4d as lib;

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
        let a3: f64 = 0.37719752879919305;
        let r = lib::point_from_coords(a0, a1, a2, a3);
        check("point_from_coords", "e0123", r.e0123, 0.3771975287992, 1.0);
        check("point_from_coords", "e0124", r.e0124, 0.3693008894361, 1.0);
        check("point_from_coords", "e0134", r.e0134, -0.4435844416745, 1.0);
        check("point_from_coords", "e0234", r.e0234, 0.0, 1.0);
        check("point_from_coords", "e1234", r.e1234, 1.0, 1.0);
    }
    {
        let a0: f64 = -2.7149542131173803;
        let a1: f64 = 0.0;
        let a2: f64 = 0.027024126157381423;
        let a3: f64 = 0.36392413218938385;
        let r = lib::point_from_coords(a0, a1, a2, a3);
        check(
            "point_from_coords",
            "e0123",
            r.e0123,
            0.3639241321894,
            2.714954213117,
        );
        check(
            "point_from_coords",
            "e0124",
            r.e0124,
            -0.02702412615738,
            2.714954213117,
        );
        check("point_from_coords", "e0134", r.e0134, 0.0, 2.714954213117);
        check(
            "point_from_coords",
            "e0234",
            r.e0234,
            2.714954213117,
            2.714954213117,
        );
        check("point_from_coords", "e1234", r.e1234, 1.0, 2.714954213117);
    }
}

#[test]
fn direction_from_coords_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -0.4941041465525846;
        let a2: f64 = 0.9634552082230138;
        let a3: f64 = 1.8631333760213111;
        let r = lib::direction_from_coords(a0, a1, a2, a3);
        check(
            "direction_from_coords",
            "e0123",
            r.e0123,
            1.863133376021,
            1.863133376021,
        );
        check(
            "direction_from_coords",
            "e0124",
            r.e0124,
            -0.963455208223,
            1.863133376021,
        );
        check(
            "direction_from_coords",
            "e0134",
            r.e0134,
            -0.4941041465526,
            1.863133376021,
        );
        check(
            "direction_from_coords",
            "e0234",
            r.e0234,
            0.0,
            1.863133376021,
        );
    }
    {
        let a0: f64 = 0.7247487119635323;
        let a1: f64 = 0.0;
        let a2: f64 = -1.5601877603145236;
        let a3: f64 = -1.306286733139481;
        let r = lib::direction_from_coords(a0, a1, a2, a3);
        check(
            "direction_from_coords",
            "e0123",
            r.e0123,
            -1.306286733139,
            1.560187760315,
        );
        check(
            "direction_from_coords",
            "e0124",
            r.e0124,
            1.560187760315,
            1.560187760315,
        );
        check(
            "direction_from_coords",
            "e0134",
            r.e0134,
            0.0,
            1.560187760315,
        );
        check(
            "direction_from_coords",
            "e0234",
            r.e0234,
            -0.7247487119635,
            1.560187760315,
        );
    }
}

#[test]
fn hyperplane_from_normal_distance_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = 1.4700479007500205;
        let a2: f64 = -1.459734238469083;
        let a3: f64 = -1.6497621370651188;
        let a4: f64 = 0.05404333216325944;
        let r = lib::hyperplane_from_normal_distance(a0, a1, a2, a3, a4);
        check(
            "hyperplane_from_normal_distance",
            "e0",
            r.e0,
            -0.05404333216326,
            1.649762137065,
        );
        check(
            "hyperplane_from_normal_distance",
            "e1",
            r.e1,
            0.0,
            1.649762137065,
        );
        check(
            "hyperplane_from_normal_distance",
            "e2",
            r.e2,
            1.47004790075,
            1.649762137065,
        );
        check(
            "hyperplane_from_normal_distance",
            "e3",
            r.e3,
            -1.459734238469,
            1.649762137065,
        );
        check(
            "hyperplane_from_normal_distance",
            "e4",
            r.e4,
            -1.649762137065,
            1.649762137065,
        );
    }
    {
        let a0: f64 = -0.24666573425520405;
        let a1: f64 = 0.0;
        let a2: f64 = -0.24104857312883254;
        let a3: f64 = 0.6524554798198381;
        let a4: f64 = -0.195726021996275;
        let r = lib::hyperplane_from_normal_distance(a0, a1, a2, a3, a4);
        check(
            "hyperplane_from_normal_distance",
            "e0",
            r.e0,
            0.1957260219963,
            1.0,
        );
        check(
            "hyperplane_from_normal_distance",
            "e1",
            r.e1,
            -0.2466657342552,
            1.0,
        );
        check("hyperplane_from_normal_distance", "e2", r.e2, 0.0, 1.0);
        check(
            "hyperplane_from_normal_distance",
            "e3",
            r.e3,
            -0.2410485731288,
            1.0,
        );
        check(
            "hyperplane_from_normal_distance",
            "e4",
            r.e4,
            0.6524554798198,
            1.0,
        );
    }
}

#[test]
fn translator_from_vector_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = -1.151157103749474;
        let a2: f64 = -0.9642848096245376;
        let a3: f64 = -0.055126589827765235;
        let r = lib::translator_from_vector(a0, a1, a2, a3);
        check("translator_from_vector", "s", r.s, 1.0, 1.0);
        check("translator_from_vector", "e01", r.e01, 0.0, 1.0);
        check("translator_from_vector", "e02", r.e02, 0.5755785518747, 1.0);
        check("translator_from_vector", "e03", r.e03, 0.4821424048123, 1.0);
        check(
            "translator_from_vector",
            "e04",
            r.e04,
            0.02756329491388,
            1.0,
        );
    }
    {
        let a0: f64 = 1.325698871647581;
        let a1: f64 = 0.0;
        let a2: f64 = -0.42475264494872605;
        let a3: f64 = -1.188733297668165;
        let r = lib::translator_from_vector(a0, a1, a2, a3);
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
        check("translator_from_vector", "e04", r.e04, 0.5943666488341, 1.0);
    }
}

#[test]
fn motor_on_unit_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.5161988602495199,
            e0124: -1.4575751670623756,
            e0134: 0.706145840527778,
            e0234: -1.394471341529433,
            e1234: 1.0,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check(
            "motor_on_unit_point",
            "e0123",
            r.e0123,
            -0.5161988602495,
            1.457575167062,
        );
        check(
            "motor_on_unit_point",
            "e0124",
            r.e0124,
            -1.457575167062,
            1.457575167062,
        );
        check(
            "motor_on_unit_point",
            "e0134",
            r.e0134,
            0.7061458405278,
            1.457575167062,
        );
        check(
            "motor_on_unit_point",
            "e0234",
            r.e0234,
            -1.394471341529,
            1.457575167062,
        );
        check("motor_on_unit_point", "e1234", r.e1234, 1.0, 1.457575167062);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.3474642363183371,
            e02: -0.053549904949660915,
            e03: 0.09769449652190165,
            e04: 0.4262452782877372,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -2.0344570853012844,
            e0124: -1.8073817453253072,
            e0134: -0.8076948481754526,
            e0234: 1.8681707610320655,
            e1234: 1.0,
        };
        let r = lib::motor_on_unit_point(a0, a1);
        check(
            "motor_on_unit_point",
            "e0123",
            r.e0123,
            -2.886947641877,
            2.886947641877,
        );
        check(
            "motor_on_unit_point",
            "e0124",
            r.e0124,
            -1.611992752282,
            2.886947641877,
        );
        check(
            "motor_on_unit_point",
            "e0134",
            r.e0134,
            -0.7005950382761,
            2.886947641877,
        );
        check(
            "motor_on_unit_point",
            "e0234",
            r.e0234,
            2.563099233669,
            2.886947641877,
        );
        check("motor_on_unit_point", "e1234", r.e1234, 1.0, 2.886947641877);
    }
}

#[test]
fn join_unit_points_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: -1144.9348784281483,
            e0124: 418.2677889810641,
            e0134: 676.7043121943892,
            e0234: 1277.4195751129676,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: 527.9227093272098,
            e0124: -912.0921095296741,
            e0134: 387.84722103527406,
            e0234: -570.8136342982589,
            e1234: 1.0,
        };
        let r = lib::join_unit_points(a0, a1);
        check(
            "join_unit_points",
            "e012",
            r.e012,
            823473.0041564,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e013",
            r.e013,
            -801307.3847718,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e014",
            r.e014,
            779440.6632421,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e023",
            r.e023,
            -20834.36405084,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e024",
            r.e024,
            926371.3582811,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e034",
            r.e034,
            -881715.6800926,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e123",
            r.e123,
            -1672.857587755,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e124",
            r.e124,
            1330.359898511,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e134",
            r.e134,
            288.8570911591,
            926371.3582811,
        );
        check(
            "join_unit_points",
            "e234",
            r.e234,
            1848.233209411,
            926371.3582811,
        );
    }
    {
        let a0 = lib::Point {
            e0123: -0.0022274074550561324,
            e0124: 0.0009046332753723224,
            e0134: -0.0006995236799642467,
            e0234: 0.0009656133721215385,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: 0.0015086242444625744,
            e0124: 0.0011930282434380883,
            e0134: 0.0011096324649397772,
            e0234: 0.0002903646109757066,
            e1234: 1.0,
        };
        let r = lib::join_unit_points(a0, a1);
        check("join_unit_points", "e012", r.e012, -4.022111695101e-06, 1.0);
        check("join_unit_points", "e013", r.e013, -1.416285241609e-06, 1.0);
        check("join_unit_points", "e014", r.e014, 1.838361958369e-06, 1.0);
        check("join_unit_points", "e023", r.e023, -2.103508043132e-06, 1.0);
        check("join_unit_points", "e024", r.e024, -8.893305361033e-07, 1.0);
        check("join_unit_points", "e034", r.e034, -1.274592867487e-06, 1.0);
        check("join_unit_points", "e123", r.e123, -0.003736031699519, 1.0);
        check("join_unit_points", "e124", r.e124, -0.0002883949680658, 1.0);
        check("join_unit_points", "e134", r.e134, -0.001809156144904, 1.0);
        check("join_unit_points", "e234", r.e234, 0.0006752487611458, 1.0);
    }
}

#[test]
fn distance_points_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 1682.7209002785553,
            e0124: -731.2943679869139,
            e0134: 621.8834818551024,
            e0234: 122.55781593927748,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: -369.38592108129643,
            e0124: 104.00899739679143,
            e0134: -954.8012875230979,
            e0234: -228.2609862450569,
            e1234: 1.0,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 2741.875783556, 2741.875783556);
    }
    {
        let a0 = lib::Point {
            e0123: -0.0019697894204695836,
            e0124: 0.0028239444425348335,
            e0134: -0.0007416991798191539,
            e0234: -0.0001256313799221152,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: 0.0007588434282687906,
            e0124: -0.0003437758551572422,
            e0134: -0.000297648255565033,
            e0234: -0.0001233741031886138,
            e1234: 1.0,
        };
        let r = lib::distance_points(a0, a1);
        check("distance_points", "s", r, 0.004204411424475, 1.0);
    }
}

#[test]
fn distance_point_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.10203147768095211,
            e0124: 0.5099531275095563,
            e0134: -0.5545988753342372,
            e0234: 0.8719312653878311,
            e1234: 1.1260882384022985,
        };
        let r = lib::distance_point_hyperplane(a0, a1);
        check("distance_point_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.6002906214026054,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.809639137760615,
            e0124: -0.004477869710597741,
            e0134: -0.7793743905403386,
            e0234: 0.004362152461843692,
            e1234: 0.22063974065036693,
        };
        let r = lib::distance_point_hyperplane(a0, a1);
        check(
            "distance_point_hyperplane",
            "e01234",
            r.e01234,
            -0.1324479670211,
            1.0,
        );
    }
}

#[test]
fn sqrt_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e01", r.e01, 0.0, 1.0);
        check("sqrt_motor", "e02", r.e02, 0.0, 1.0);
        check("sqrt_motor", "e03", r.e03, 0.0, 1.0);
        check("sqrt_motor", "e04", r.e04, 0.0, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
        check("sqrt_motor", "e13", r.e13, 0.0, 1.0);
        check("sqrt_motor", "e14", r.e14, 0.0, 1.0);
        check("sqrt_motor", "e23", r.e23, 0.0, 1.0);
        check("sqrt_motor", "e24", r.e24, 0.0, 1.0);
        check("sqrt_motor", "e34", r.e34, 0.0, 1.0);
        check("sqrt_motor", "e0123", r.e0123, 0.0, 1.0);
        check("sqrt_motor", "e0124", r.e0124, 0.0, 1.0);
        check("sqrt_motor", "e0134", r.e0134, 0.0, 1.0);
        check("sqrt_motor", "e0234", r.e0234, 0.0, 1.0);
        check("sqrt_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.2700467028295194,
            e02: 0.9638984661061456,
            e03: 0.6729816695852564,
            e04: 1.8771903353069521,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::sqrt_motor(a0);
        check("sqrt_motor", "s", r.s, 1.0, 1.0);
        check("sqrt_motor", "e01", r.e01, 0.1350233514148, 1.0);
        check("sqrt_motor", "e02", r.e02, 0.4819492330531, 1.0);
        check("sqrt_motor", "e03", r.e03, 0.3364908347926, 1.0);
        check("sqrt_motor", "e04", r.e04, 0.9385951676535, 1.0);
        check("sqrt_motor", "e12", r.e12, 0.0, 1.0);
        check("sqrt_motor", "e13", r.e13, 0.0, 1.0);
        check("sqrt_motor", "e14", r.e14, 0.0, 1.0);
        check("sqrt_motor", "e23", r.e23, 0.0, 1.0);
        check("sqrt_motor", "e24", r.e24, 0.0, 1.0);
        check("sqrt_motor", "e34", r.e34, 0.0, 1.0);
        check("sqrt_motor", "e0123", r.e0123, 0.0, 1.0);
        check("sqrt_motor", "e0124", r.e0124, 0.0, 1.0);
        check("sqrt_motor", "e0134", r.e0134, 0.0, 1.0);
        check("sqrt_motor", "e0234", r.e0234, 0.0, 1.0);
        check("sqrt_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn log_of_exp_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 2277.3342982189965,
            e02: -1990.221521133353,
            e03: -130.7675557006455,
            e04: -997.0205722897643,
            e12: -565.7194888799239,
            e13: 1902.3131389272285,
            e14: 2077.0948644599175,
            e23: -212.67278644697853,
            e24: 1389.5386112327487,
            e34: -1123.763077668386,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e01", r.e01, -1.792912931231, 3.265065606651);
        check("log_of_exp", "e02", r.e02, 3.265065606651, 3.265065606651);
        check("log_of_exp", "e03", r.e03, -0.4304719684095, 3.265065606651);
        check("log_of_exp", "e04", r.e04, 1.647473855885, 3.265065606651);
        check("log_of_exp", "e12", r.e12, -0.4193515866719, 3.265065606651);
        check("log_of_exp", "e13", r.e13, -0.285429944329, 3.265065606651);
        check("log_of_exp", "e14", r.e14, 0.1163183331329, 3.265065606651);
        check("log_of_exp", "e23", r.e23, 0.6623701869082, 3.265065606651);
        check("log_of_exp", "e24", r.e24, -0.4995937019856, 3.265065606651);
        check("log_of_exp", "e34", r.e34, -0.2862722604684, 3.265065606651);
    }
    {
        let a0 = lib::Plane {
            e01: -0.0005193386627131423,
            e02: 0.0013598290248328098,
            e03: -0.0007672940369802989,
            e04: 0.0005358678046680205,
            e12: 5.770921799077214e-05,
            e13: 0.0011200708404854954,
            e14: 0.0002186109881827558,
            e23: -6.680910488754798e-05,
            e24: -0.0017280197760238944,
            e34: -0.0007094442601110982,
        };
        let r = lib::log_of_exp(a0);
        check("log_of_exp", "e01", r.e01, -0.0005193386627131, 1.0);
        check("log_of_exp", "e02", r.e02, 0.001359829024833, 1.0);
        check("log_of_exp", "e03", r.e03, -0.0007672940369803, 1.0);
        check("log_of_exp", "e04", r.e04, 0.000535867804668, 1.0);
        check("log_of_exp", "e12", r.e12, 5.770921799077e-05, 1.0);
        check("log_of_exp", "e13", r.e13, 0.001120070840485, 1.0);
        check("log_of_exp", "e14", r.e14, 0.0002186109881828, 1.0);
        check("log_of_exp", "e23", r.e23, -6.680910488755e-05, 1.0);
        check("log_of_exp", "e24", r.e24, -0.001728019776024, 1.0);
        check("log_of_exp", "e34", r.e34, -0.0007094442601111, 1.0);
    }
}

#[test]
fn rotor_from_bivector_matches_reference() {
    {
        let a0: f64 = 0.0;
        let a1: f64 = 1.4262037338169626;
        let r = lib::rotor_from_bivector(a0, a1);
        check("rotor_from_bivector", "s", r.s, 0.1440892860758, 1.0);
        check("rotor_from_bivector", "e12", r.e12, 0.0, 1.0);
        check("rotor_from_bivector", "e13", r.e13, 0.0, 1.0);
        check("rotor_from_bivector", "e14", r.e14, 0.0, 1.0);
        check("rotor_from_bivector", "e23", r.e23, 0.0, 1.0);
        check("rotor_from_bivector", "e24", r.e24, 0.0, 1.0);
        check("rotor_from_bivector", "e34", r.e34, 0.9895646909819, 1.0);
        check("rotor_from_bivector", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0: f64 = 0.8181274116284563;
        let a1: f64 = 0.0;
        let r = lib::rotor_from_bivector(a0, a1);
        check("rotor_from_bivector", "s", r.s, 0.6835891455324, 1.0);
        check("rotor_from_bivector", "e12", r.e12, 0.729867029061, 1.0);
        check("rotor_from_bivector", "e13", r.e13, 0.0, 1.0);
        check("rotor_from_bivector", "e14", r.e14, 0.0, 1.0);
        check("rotor_from_bivector", "e23", r.e23, 0.0, 1.0);
        check("rotor_from_bivector", "e24", r.e24, 0.0, 1.0);
        check("rotor_from_bivector", "e34", r.e34, 0.0, 1.0);
        check("rotor_from_bivector", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_hyperplane_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.3636422800341939,
            e1: 0.45075449430002423,
            e2: -1.2685019884907907,
            e3: -0.06894624785749676,
            e4: -0.26055090320133695,
        };
        let r = lib::gp_hyperplane_hyperplane(a0, a1);
        check("gp_hyperplane_hyperplane", "s", r.s, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e01", r.e01, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e02", r.e02, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e03", r.e03, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e04", r.e04, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e12", r.e12, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e13", r.e13, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e14", r.e14, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e23", r.e23, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e24", r.e24, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e34", r.e34, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.049986015793538396,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.3761615451972713,
            e1: 0.21725959057481722,
            e2: -2.1129325889390485,
            e3: 1.0419111562460388,
            e4: 0.03622737050106451,
        };
        let r = lib::gp_hyperplane_hyperplane(a0, a1);
        check("gp_hyperplane_hyperplane", "s", r.s, 0.0, 1.0);
        check(
            "gp_hyperplane_hyperplane",
            "e01",
            r.e01,
            -0.01085994132577,
            1.0,
        );
        check(
            "gp_hyperplane_hyperplane",
            "e02",
            r.e02,
            0.1056170817614,
            1.0,
        );
        check(
            "gp_hyperplane_hyperplane",
            "e03",
            r.e03,
            -0.05208098751158,
            1.0,
        );
        check(
            "gp_hyperplane_hyperplane",
            "e04",
            r.e04,
            -0.001810861914025,
            1.0,
        );
        check("gp_hyperplane_hyperplane", "e12", r.e12, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e13", r.e13, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e14", r.e14, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e23", r.e23, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e24", r.e24, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e34", r.e34, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_hyperplane_hyperplane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_hyperplane_plane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.9016950362003665,
            e02: 1.3223517283454513,
            e03: -2.4417621871633903,
            e04: 0.6387310926211321,
            e12: 0.6121496230486083,
            e13: 1.2658243747945446,
            e14: -0.4817513570137853,
            e23: 0.04597500770052085,
            e24: -0.686373569640551,
            e34: 0.8331896429181569,
        };
        let r = lib::gp_hyperplane_plane(a0, a1);
        check("gp_hyperplane_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_plane", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_plane", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_plane", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_plane", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_plane", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_plane", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_plane", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_plane", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_plane", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_plane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 1.1672060131785715,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.33194323330596237,
            e02: -1.0408284007749322,
            e03: 0.7502278554219572,
            e04: -1.2563349651813087,
            e12: 0.19842826640446762,
            e13: -0.45890356554464284,
            e14: -0.7039814287277375,
            e23: 1.050498417106289,
            e24: 0.21557816816252307,
            e34: 0.8524085780622488,
        };
        let r = lib::gp_hyperplane_plane(a0, a1);
        check("gp_hyperplane_plane", "e0", r.e0, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e1", r.e1, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e2", r.e2, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e3", r.e3, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e4", r.e4, 0.0, 1.226148069281);
        check(
            "gp_hyperplane_plane",
            "e012",
            r.e012,
            0.2316066657319,
            1.226148069281,
        );
        check(
            "gp_hyperplane_plane",
            "e013",
            r.e013,
            -0.5356350011728,
            1.226148069281,
        );
        check(
            "gp_hyperplane_plane",
            "e014",
            r.e014,
            -0.8216913567771,
            1.226148069281,
        );
        check(
            "gp_hyperplane_plane",
            "e023",
            r.e023,
            1.226148069281,
            1.226148069281,
        );
        check(
            "gp_hyperplane_plane",
            "e024",
            r.e024,
            0.2516241341893,
            1.226148069281,
        );
        check(
            "gp_hyperplane_plane",
            "e034",
            r.e034,
            0.9949364179993,
            1.226148069281,
        );
        check("gp_hyperplane_plane", "e123", r.e123, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e124", r.e124, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e134", r.e134, 0.0, 1.226148069281);
        check("gp_hyperplane_plane", "e234", r.e234, 0.0, 1.226148069281);
        check(
            "gp_hyperplane_plane",
            "e01234",
            r.e01234,
            0.0,
            1.226148069281,
        );
    }
}

#[test]
fn gp_hyperplane_line_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.08334589343281604,
            e013: -0.37809994128395885,
            e014: -0.8641919731615959,
            e023: 1.206691363251324,
            e024: 1.0706739734390665,
            e034: 1.161618878512305,
            e123: 0.8434616175912012,
            e124: -2.2610927141441666,
            e134: 0.765501057224564,
            e234: 1.1072569031252237,
        };
        let r = lib::gp_hyperplane_line(a0, a1);
        check("gp_hyperplane_line", "s", r.s, 0.0, 1.0);
        check("gp_hyperplane_line", "e01", r.e01, 0.0, 1.0);
        check("gp_hyperplane_line", "e02", r.e02, 0.0, 1.0);
        check("gp_hyperplane_line", "e03", r.e03, 0.0, 1.0);
        check("gp_hyperplane_line", "e04", r.e04, 0.0, 1.0);
        check("gp_hyperplane_line", "e12", r.e12, 0.0, 1.0);
        check("gp_hyperplane_line", "e13", r.e13, 0.0, 1.0);
        check("gp_hyperplane_line", "e14", r.e14, 0.0, 1.0);
        check("gp_hyperplane_line", "e23", r.e23, 0.0, 1.0);
        check("gp_hyperplane_line", "e24", r.e24, 0.0, 1.0);
        check("gp_hyperplane_line", "e34", r.e34, 0.0, 1.0);
        check("gp_hyperplane_line", "e0123", r.e0123, 0.0, 1.0);
        check("gp_hyperplane_line", "e0124", r.e0124, 0.0, 1.0);
        check("gp_hyperplane_line", "e0134", r.e0134, 0.0, 1.0);
        check("gp_hyperplane_line", "e0234", r.e0234, 0.0, 1.0);
        check("gp_hyperplane_line", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.34996245429348827,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.7876489300174873,
            e013: 0.08632128250009008,
            e014: 1.0182779303663019,
            e023: -0.3117820439291622,
            e024: -0.47462475891578376,
            e034: 0.6550585761315181,
            e123: -0.1316628083941977,
            e124: 1.9571128231865442,
            e134: -1.1347018479496247,
            e234: -0.10902962810796817,
        };
        let r = lib::gp_hyperplane_line(a0, a1);
        check("gp_hyperplane_line", "s", r.s, 0.0, 1.0);
        check("gp_hyperplane_line", "e01", r.e01, 0.0, 1.0);
        check("gp_hyperplane_line", "e02", r.e02, 0.0, 1.0);
        check("gp_hyperplane_line", "e03", r.e03, 0.0, 1.0);
        check("gp_hyperplane_line", "e04", r.e04, 0.0, 1.0);
        check("gp_hyperplane_line", "e12", r.e12, 0.0, 1.0);
        check("gp_hyperplane_line", "e13", r.e13, 0.0, 1.0);
        check("gp_hyperplane_line", "e14", r.e14, 0.0, 1.0);
        check("gp_hyperplane_line", "e23", r.e23, 0.0, 1.0);
        check("gp_hyperplane_line", "e24", r.e24, 0.0, 1.0);
        check("gp_hyperplane_line", "e34", r.e34, 0.0, 1.0);
        check(
            "gp_hyperplane_line",
            "e0123",
            r.e0123,
            0.04607703956481,
            1.0,
        );
        check(
            "gp_hyperplane_line",
            "e0124",
            r.e0124,
            -0.6849160069316,
            1.0,
        );
        check("gp_hyperplane_line", "e0134", r.e0134, 0.3971030435998, 1.0);
        check(
            "gp_hyperplane_line",
            "e0234",
            r.e0234,
            0.03815627624337,
            1.0,
        );
        check("gp_hyperplane_line", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_hyperplane_point_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.5785220754798717,
            e0124: -0.8560637646775948,
            e0134: 0.39488173895365314,
            e0234: -0.977437006939961,
            e1234: 1.6212270471224373,
        };
        let r = lib::gp_hyperplane_point(a0, a1);
        check("gp_hyperplane_point", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_point", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_point", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_point", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_point", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_point", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_point", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_point", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_point", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_point", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_point", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_point", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_point", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_point", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_point", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_point", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.9719408963806051,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.2219096799334905,
            e0124: -0.6171930576943724,
            e0134: -0.6391281341756673,
            e0234: 1.2470183750780424,
            e1234: 0.4383252783474403,
        };
        let r = lib::gp_hyperplane_point(a0, a1);
        check("gp_hyperplane_point", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_point", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_point", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_point", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_point", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_point", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_point", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_point", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_point", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_point", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_point", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_point", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_point", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_point", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_point", "e234", r.e234, 0.0, 1.0);
        check(
            "gp_hyperplane_point",
            "e01234",
            r.e01234,
            0.4260262639433,
            1.0,
        );
    }
}

#[test]
fn gp_hyperplane_direction_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.6876744393213965,
            e0124: -0.23817650752215722,
            e0134: -0.9003668886879197,
            e0234: -1.3824537048257308,
        };
        let r = lib::gp_hyperplane_direction(a0, a1);
        check("gp_hyperplane_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_direction", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_direction", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_direction", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_direction", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_direction", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_direction", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_direction", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_direction", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_direction", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_direction", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.7916309827977004,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.5882845022377791,
            e0124: 1.4006699916593865,
            e0134: -1.3186707554115913,
            e0234: 0.5019170272665952,
        };
        let r = lib::gp_hyperplane_direction(a0, a1);
        check("gp_hyperplane_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_direction", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_direction", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_direction", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_direction", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_direction", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_direction", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_direction", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_direction", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_direction", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_direction", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_hyperplane_rotor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.4052461755967907,
            e12: 1.2607012708497958,
            e13: -0.07207712209786132,
            e14: -0.16789329397307345,
            e23: -1.0603856523649806,
            e24: -0.023032141035199766,
            e34: 0.003238127512862221,
            e1234: 1.3987896794545491,
        };
        let r = lib::gp_hyperplane_rotor(a0, a1);
        check("gp_hyperplane_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.42210737565475903,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.2393348607290928,
            e12: -0.014320434788244817,
            e13: 0.45426783416581745,
            e14: 0.09355770116295976,
            e23: 1.1172913883192357,
            e24: 1.5318669620677474,
            e34: -1.9315880848528637,
            e1234: -0.6682576054920432,
        };
        let r = lib::gp_hyperplane_rotor(a0, a1);
        check("gp_hyperplane_rotor", "e0", r.e0, 0.5231323856198, 1.0);
        check("gp_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check(
            "gp_hyperplane_rotor",
            "e012",
            r.e012,
            0.006044761146701,
            1.0,
        );
        check("gp_hyperplane_rotor", "e013", r.e013, -0.1917498033241, 1.0);
        check(
            "gp_hyperplane_rotor",
            "e014",
            r.e014,
            -0.03949139571019,
            1.0,
        );
        check("gp_hyperplane_rotor", "e023", r.e023, -0.4716169357651, 1.0);
        check("gp_hyperplane_rotor", "e024", r.e024, -0.6466123432106, 1.0);
        check("gp_hyperplane_rotor", "e034", r.e034, 0.8153375773432, 1.0);
        check("gp_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check(
            "gp_hyperplane_rotor",
            "e01234",
            r.e01234,
            0.2820764641156,
            1.0,
        );
    }
}

#[test]
fn gp_hyperplane_translator_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.14161979889777132,
            e01: -0.12875877498761107,
            e02: -0.3005694066888855,
            e03: 0.0965001533804749,
            e04: -1.1950246270041494,
        };
        let r = lib::gp_hyperplane_translator(a0, a1);
        check("gp_hyperplane_translator", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_translator", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_translator", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_translator", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_translator", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_translator", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_translator", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_translator", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_translator", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_translator", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_translator", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -1.7027955602149205,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.2333650454566637,
            e01: 1.1359017872594694,
            e02: -1.4340728655081023,
            e03: -0.6210150440629448,
            e04: -1.9765515333965051,
        };
        let r = lib::gp_hyperplane_translator(a0, a1);
        check("gp_hyperplane_translator", "e0", r.e0, 0.397372963313, 1.0);
        check("gp_hyperplane_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_translator", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_translator", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_translator", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_translator", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_translator", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_translator", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_translator", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_translator", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_translator", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_translator", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_hyperplane_motor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.0382426358381678,
            e01: -0.4524523546718849,
            e02: 2.4355796609054976,
            e03: 0.20383057931725063,
            e04: -0.7312608852705004,
            e12: -0.1960009542921798,
            e13: -0.3687328387221813,
            e14: -1.1457576734829638,
            e23: 1.183583127160163,
            e24: -0.976642958140497,
            e34: -0.32233158243667154,
            e0123: 0.12142957606781213,
            e0124: -0.08324084256347761,
            e0134: -0.875013447212891,
            e0234: 0.5899667298374641,
            e1234: 0.37739117598607125,
        };
        let r = lib::gp_hyperplane_motor(a0, a1);
        check("gp_hyperplane_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_hyperplane_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_motor", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_motor", "e012", r.e012, 0.0, 1.0);
        check("gp_hyperplane_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_hyperplane_motor", "e014", r.e014, 0.0, 1.0);
        check("gp_hyperplane_motor", "e023", r.e023, 0.0, 1.0);
        check("gp_hyperplane_motor", "e024", r.e024, 0.0, 1.0);
        check("gp_hyperplane_motor", "e034", r.e034, 0.0, 1.0);
        check("gp_hyperplane_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_motor", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_motor", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_motor", "e234", r.e234, 0.0, 1.0);
        check("gp_hyperplane_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.2624495005971273,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.46048812687330004,
            e01: -1.4386089348690758,
            e02: -0.5486185152830524,
            e03: 0.6031925957850283,
            e04: -1.671769011591524,
            e12: 0.46059279171019313,
            e13: -1.1372328720012328,
            e14: 2.0609587675724557,
            e23: -0.6986241419460234,
            e24: -1.3487809840354223,
            e34: -0.22480097647572655,
            e0123: 1.2362777477468174,
            e0124: 0.6014628966446273,
            e0134: -1.3888005991756733,
            e0234: 1.1213239058597293,
            e1234: -0.4124592760086202,
        };
        let r = lib::gp_hyperplane_motor(a0, a1);
        check("gp_hyperplane_motor", "e0", r.e0, 0.1208548789288, 1.0);
        check("gp_hyperplane_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_hyperplane_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_hyperplane_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_hyperplane_motor", "e4", r.e4, 0.0, 1.0);
        check("gp_hyperplane_motor", "e012", r.e012, 0.120882348163, 1.0);
        check("gp_hyperplane_motor", "e013", r.e013, -0.2984661993194, 1.0);
        check("gp_hyperplane_motor", "e014", r.e014, 0.5408975993007, 1.0);
        check("gp_hyperplane_motor", "e023", r.e023, -0.1833535571588, 1.0);
        check("gp_hyperplane_motor", "e024", r.e024, -0.353986895675, 1.0);
        check("gp_hyperplane_motor", "e034", r.e034, -0.0589989040098, 1.0);
        check("gp_hyperplane_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_hyperplane_motor", "e124", r.e124, 0.0, 1.0);
        check("gp_hyperplane_motor", "e134", r.e134, 0.0, 1.0);
        check("gp_hyperplane_motor", "e234", r.e234, 0.0, 1.0);
        check(
            "gp_hyperplane_motor",
            "e01234",
            r.e01234,
            -0.1082497310051,
            1.0,
        );
    }
}

#[test]
fn gp_plane_hyperplane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.4037121009543976,
            e1: -1.4129118870720856,
            e2: -0.9481811108390397,
            e3: -0.9259224502771185,
            e4: 0.6985507713708112,
        };
        let r = lib::gp_plane_hyperplane(a0, a1);
        check("gp_plane_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_plane_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_plane_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_plane_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_plane_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_plane_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_plane_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_plane_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_plane_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_plane_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 1.9832389420334418,
            e02: 0.06841995672878595,
            e03: -1.0983589017045454,
            e04: -1.8142025844298864,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -1.8314236257750347,
            e1: 2.1814221221291716,
            e2: -0.7567169506060485,
            e3: 1.0571976828326524,
            e4: -2.0595788934635513,
        };
        let r = lib::gp_plane_hyperplane(a0, a1);
        check(
            "gp_plane_hyperplane",
            "e0",
            r.e0,
            6.849817626162,
            6.849817626162,
        );
        check("gp_plane_hyperplane", "e1", r.e1, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e2", r.e2, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e3", r.e3, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e4", r.e4, 0.0, 6.849817626162);
        check(
            "gp_plane_hyperplane",
            "e012",
            r.e012,
            -1.650003331742,
            6.849817626162,
        );
        check(
            "gp_plane_hyperplane",
            "e013",
            r.e013,
            4.492660020237,
            6.849817626162,
        );
        check(
            "gp_plane_hyperplane",
            "e014",
            r.e014,
            -0.1270954140078,
            6.849817626162,
        );
        check(
            "gp_plane_hyperplane",
            "e023",
            r.e023,
            -0.7588133790557,
            6.849817626162,
        );
        check(
            "gp_plane_hyperplane",
            "e024",
            r.e024,
            -1.513754146242,
            6.849817626162,
        );
        check(
            "gp_plane_hyperplane",
            "e034",
            r.e034,
            4.180127579847,
            6.849817626162,
        );
        check("gp_plane_hyperplane", "e123", r.e123, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e124", r.e124, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e134", r.e134, 0.0, 6.849817626162);
        check("gp_plane_hyperplane", "e234", r.e234, 0.0, 6.849817626162);
        check(
            "gp_plane_hyperplane",
            "e01234",
            r.e01234,
            0.0,
            6.849817626162,
        );
    }
}

#[test]
fn gp_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.5232922901323269,
            e02: 0.4580867507435998,
            e03: -2.21191917998374,
            e04: -1.326156127612649,
            e12: 0.41663788777643584,
            e13: 0.49415145000886734,
            e14: 1.207043547670877,
            e23: 0.4650517433442417,
            e24: 2.508624429244498,
            e34: -1.8466057807649001,
        };
        let r = lib::gp_plane_plane(a0, a1);
        check("gp_plane_plane", "s", r.s, 0.0, 1.0);
        check("gp_plane_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.11307378716831373,
            e02: 1.6251644894293038,
            e03: -0.28977701196458605,
            e04: -0.23327814076969777,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.33789599975087575,
            e02: 0.22718713336373264,
            e03: -0.5296979650952793,
            e04: -0.6465340093656705,
            e12: -0.6370696719845478,
            e13: -1.6138955130308938,
            e14: -0.6288348617839948,
            e23: 0.00764547470114058,
            e24: -1.0338973732566754,
            e34: -0.514394099202336,
        };
        let r = lib::gp_plane_plane(a0, a1);
        check("gp_plane_plane", "s", r.s, 0.0, 2.808318326167);
        check(
            "gp_plane_plane",
            "e01",
            r.e01,
            0.4209797614044,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e02",
            r.e02,
            -0.3110060546674,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e03",
            r.e03,
            -0.2900610228481,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e04",
            r.e04,
            -1.602298451017,
            2.808318326167,
        );
        check("gp_plane_plane", "e12", r.e12, 0.0, 2.808318326167);
        check("gp_plane_plane", "e13", r.e13, 0.0, 2.808318326167);
        check("gp_plane_plane", "e14", r.e14, 0.0, 2.808318326167);
        check("gp_plane_plane", "e23", r.e23, 0.0, 2.808318326167);
        check("gp_plane_plane", "e24", r.e24, 0.0, 2.808318326167);
        check("gp_plane_plane", "e34", r.e34, 0.0, 2.808318326167);
        check(
            "gp_plane_plane",
            "e0123",
            r.e0123,
            2.808318326167,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e0124",
            r.e0124,
            1.05366782417,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e0134",
            r.e0134,
            0.1361001685156,
            2.808318326167,
        );
        check(
            "gp_plane_plane",
            "e0234",
            r.e0234,
            -1.13735823722,
            2.808318326167,
        );
        check("gp_plane_plane", "e1234", r.e1234, 0.0, 2.808318326167);
    }
}

#[test]
fn gp_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: -1.442971837311607,
            e013: -1.5985696248463532,
            e014: 0.03729690292307288,
            e023: -0.5864235474888284,
            e024: 1.0122780997185685,
            e034: 0.5621026737454651,
            e123: 0.24200723809168115,
            e124: 0.1138815712595874,
            e134: 1.0406844000772393,
            e234: 1.3640052866658923,
        };
        let r = lib::gp_plane_line(a0, a1);
        check("gp_plane_line", "e0", r.e0, 0.0, 1.0);
        check("gp_plane_line", "e1", r.e1, 0.0, 1.0);
        check("gp_plane_line", "e2", r.e2, 0.0, 1.0);
        check("gp_plane_line", "e3", r.e3, 0.0, 1.0);
        check("gp_plane_line", "e4", r.e4, 0.0, 1.0);
        check("gp_plane_line", "e012", r.e012, 0.0, 1.0);
        check("gp_plane_line", "e013", r.e013, 0.0, 1.0);
        check("gp_plane_line", "e014", r.e014, 0.0, 1.0);
        check("gp_plane_line", "e023", r.e023, 0.0, 1.0);
        check("gp_plane_line", "e024", r.e024, 0.0, 1.0);
        check("gp_plane_line", "e034", r.e034, 0.0, 1.0);
        check("gp_plane_line", "e123", r.e123, 0.0, 1.0);
        check("gp_plane_line", "e124", r.e124, 0.0, 1.0);
        check("gp_plane_line", "e134", r.e134, 0.0, 1.0);
        check("gp_plane_line", "e234", r.e234, 0.0, 1.0);
        check("gp_plane_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.8266709270353946,
            e02: -0.741643689079026,
            e03: 0.6624786016638358,
            e04: -0.32520966856400135,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.8664551765711321,
            e013: -1.1731127357424445,
            e014: 1.4880992220731688,
            e023: -0.8260804801030964,
            e024: 1.3728733911980853,
            e034: 0.18501644300566825,
            e123: -0.39367135391692754,
            e124: 0.8670721738613807,
            e134: 2.643394441413205,
            e234: -0.6227827029920026,
        };
        let r = lib::gp_plane_line(a0, a1);
        check("gp_plane_line", "e0", r.e0, 0.0, 2.647100194745);
        check("gp_plane_line", "e1", r.e1, 0.0, 2.647100194745);
        check("gp_plane_line", "e2", r.e2, 0.0, 2.647100194745);
        check("gp_plane_line", "e3", r.e3, 0.0, 2.647100194745);
        check("gp_plane_line", "e4", r.e4, 0.0, 2.647100194745);
        check(
            "gp_plane_line",
            "e012",
            r.e012,
            -0.5427791023405,
            2.647100194745,
        );
        check(
            "gp_plane_line",
            "e013",
            r.e013,
            -1.15162130538,
            2.647100194745,
        );
        check(
            "gp_plane_line",
            "e014",
            r.e014,
            -1.108133647473,
            2.647100194745,
        );
        check(
            "gp_plane_line",
            "e023",
            r.e023,
            -0.1229017066624,
            2.647100194745,
        );
        check(
            "gp_plane_line",
            "e024",
            r.e024,
            1.129363571991,
            2.647100194745,
        );
        check(
            "gp_plane_line",
            "e034",
            r.e034,
            2.647100194745,
            2.647100194745,
        );
        check("gp_plane_line", "e123", r.e123, 0.0, 2.647100194745);
        check("gp_plane_line", "e124", r.e124, 0.0, 2.647100194745);
        check("gp_plane_line", "e134", r.e134, 0.0, 2.647100194745);
        check("gp_plane_line", "e234", r.e234, 0.0, 2.647100194745);
        check(
            "gp_plane_line",
            "e01234",
            r.e01234,
            1.892011481548,
            2.647100194745,
        );
    }
}

#[test]
fn gp_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.5756757304771506,
            e0124: -2.7472814479911025,
            e0134: -0.6366482869911106,
            e0234: -0.961115612995708,
            e1234: -0.45644519073124595,
        };
        let r = lib::gp_plane_point(a0, a1);
        check("gp_plane_point", "s", r.s, 0.0, 1.0);
        check("gp_plane_point", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_point", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_point", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_point", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_point", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_point", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_point", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_point", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_point", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_point", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.8018002299735265,
            e02: 1.5258311380904872,
            e03: -2.0780546886446483,
            e04: -1.9564391207422152,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: 1.371283217618686,
            e0124: -1.7142486141308473,
            e0134: 0.5919592531012813,
            e0234: 0.126033830379035,
            e1234: -0.6820777092113519,
        };
        let r = lib::gp_plane_point(a0, a1);
        check("gp_plane_point", "s", r.s, 0.0, 1.417394781647);
        check("gp_plane_point", "e01", r.e01, 0.0, 1.417394781647);
        check("gp_plane_point", "e02", r.e02, 0.0, 1.417394781647);
        check("gp_plane_point", "e03", r.e03, 0.0, 1.417394781647);
        check("gp_plane_point", "e04", r.e04, 0.0, 1.417394781647);
        check("gp_plane_point", "e12", r.e12, 0.0, 1.417394781647);
        check("gp_plane_point", "e13", r.e13, 0.0, 1.417394781647);
        check("gp_plane_point", "e14", r.e14, 0.0, 1.417394781647);
        check("gp_plane_point", "e23", r.e23, 0.0, 1.417394781647);
        check("gp_plane_point", "e24", r.e24, 0.0, 1.417394781647);
        check("gp_plane_point", "e34", r.e34, 0.0, 1.417394781647);
        check(
            "gp_plane_point",
            "e0123",
            r.e0123,
            -1.334443513687,
            1.417394781647,
        );
        check(
            "gp_plane_point",
            "e0124",
            r.e0124,
            1.417394781647,
            1.417394781647,
        );
        check(
            "gp_plane_point",
            "e0134",
            r.e0134,
            1.040735407312,
            1.417394781647,
        );
        check(
            "gp_plane_point",
            "e0234",
            r.e0234,
            0.5468900641055,
            1.417394781647,
        );
        check("gp_plane_point", "e1234", r.e1234, 0.0, 1.417394781647);
    }
}

#[test]
fn gp_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.6184762084975064,
            e0124: -1.8846169681020164,
            e0134: -0.1643916518047037,
            e0234: -1.8937054328300396,
        };
        let r = lib::gp_plane_direction(a0, a1);
        check("gp_plane_direction", "s", r.s, 0.0, 1.0);
        check("gp_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_direction", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 1.4697678809186239,
            e02: 1.0438316604503541,
            e03: -1.103391101430817,
            e04: 2.230539401713464,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.6691643455180827,
            e0124: 0.7291277448846787,
            e0134: 0.00821080922930438,
            e0234: 0.26203025814741965,
        };
        let r = lib::gp_plane_direction(a0, a1);
        check("gp_plane_direction", "s", r.s, 0.0, 1.0);
        check("gp_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_direction", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.6017887087827004,
            e12: 0.4433516990568328,
            e13: 0.7475839047491237,
            e14: -1.024683382058159,
            e23: 0.31481397766798347,
            e24: 1.1556874606949312,
            e34: 0.3659987165862089,
            e1234: -0.5415178020738054,
        };
        let r = lib::gp_plane_rotor(a0, a1);
        check("gp_plane_rotor", "s", r.s, 0.0, 1.0);
        check("gp_plane_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 1.1710610557075662,
            e02: 0.27507138631649525,
            e03: -0.7897769233545112,
            e04: -0.48104596793989624,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.40208326057418536,
            e12: 1.2690413559037583,
            e13: 0.2529928236260301,
            e14: 1.52367328702227,
            e23: -0.5226470176333671,
            e24: 0.0773086908009992,
            e34: -0.3134750620874775,
            e1234: 0.9617252369797304,
        };
        let r = lib::gp_plane_rotor(a0, a1);
        check("gp_plane_rotor", "s", r.s, 0.0, 1.859734695615);
        check(
            "gp_plane_rotor",
            "e01",
            r.e01,
            1.054551867603,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e02",
            r.e02,
            1.221140990292,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e03",
            r.e03,
            -0.3158471917082,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e04",
            r.e04,
            1.859734695615,
            1.859734695615,
        );
        check("gp_plane_rotor", "e12", r.e12, 0.0, 1.859734695615);
        check("gp_plane_rotor", "e13", r.e13, 0.0, 1.859734695615);
        check("gp_plane_rotor", "e14", r.e14, 0.0, 1.859734695615);
        check("gp_plane_rotor", "e23", r.e23, 0.0, 1.859734695615);
        check("gp_plane_rotor", "e24", r.e24, 0.0, 1.859734695615);
        check("gp_plane_rotor", "e34", r.e34, 0.0, 1.859734695615);
        check(
            "gp_plane_rotor",
            "e0123",
            r.e0123,
            -1.221268185115,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e0124",
            r.e0124,
            -1.698601352471,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e0134",
            r.e0134,
            0.4500192917611,
            1.859734695615,
        );
        check(
            "gp_plane_rotor",
            "e0234",
            r.e0234,
            1.352484811872,
            1.859734695615,
        );
        check("gp_plane_rotor", "e1234", r.e1234, 0.0, 1.859734695615);
    }
}

#[test]
fn gp_plane_translator_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.9271758143904653,
            e01: -1.2094742562903424,
            e02: 0.13830705158468998,
            e03: 0.03365908110098701,
            e04: 0.5442924976086874,
        };
        let r = lib::gp_plane_translator(a0, a1);
        check("gp_plane_translator", "s", r.s, 0.0, 1.0);
        check("gp_plane_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_translator", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_translator", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_translator", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_translator", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_translator", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.4512334695132609,
            e02: -0.7346030389005672,
            e03: 0.396255204441181,
            e04: 0.07203364465508057,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Translator {
            s: 2.6950961618938503,
            e01: 0.7407797682680386,
            e02: 0.13031428310430532,
            e03: 0.27211683540851683,
            e04: -0.10354187299108918,
        };
        let r = lib::gp_plane_translator(a0, a1);
        check("gp_plane_translator", "s", r.s, 0.0, 1.979825830656);
        check(
            "gp_plane_translator",
            "e01",
            r.e01,
            -1.216117591803,
            1.979825830656,
        );
        check(
            "gp_plane_translator",
            "e02",
            r.e02,
            -1.979825830656,
            1.979825830656,
        );
        check(
            "gp_plane_translator",
            "e03",
            r.e03,
            1.06794588062,
            1.979825830656,
        );
        check(
            "gp_plane_translator",
            "e04",
            r.e04,
            0.1941375992371,
            1.979825830656,
        );
        check("gp_plane_translator", "e12", r.e12, 0.0, 1.979825830656);
        check("gp_plane_translator", "e13", r.e13, 0.0, 1.979825830656);
        check("gp_plane_translator", "e14", r.e14, 0.0, 1.979825830656);
        check("gp_plane_translator", "e23", r.e23, 0.0, 1.979825830656);
        check("gp_plane_translator", "e24", r.e24, 0.0, 1.979825830656);
        check("gp_plane_translator", "e34", r.e34, 0.0, 1.979825830656);
        check("gp_plane_translator", "e0123", r.e0123, 0.0, 1.979825830656);
        check("gp_plane_translator", "e0124", r.e0124, 0.0, 1.979825830656);
        check("gp_plane_translator", "e0134", r.e0134, 0.0, 1.979825830656);
        check("gp_plane_translator", "e0234", r.e0234, 0.0, 1.979825830656);
        check("gp_plane_translator", "e1234", r.e1234, 0.0, 1.979825830656);
    }
}

#[test]
fn gp_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.0481166500524943,
            e01: -1.2802965172282672,
            e02: -0.6808641643880057,
            e03: 0.3828810711600948,
            e04: -0.18798347569585158,
            e12: -1.5813424183984919,
            e13: -0.7661109778639608,
            e14: -1.1487856302268917,
            e23: -0.48910469710949406,
            e24: 0.22808437312997354,
            e34: -0.4411858657788497,
            e0123: 0.6389443936995058,
            e0124: -3.116695695630181,
            e0134: 1.5345624203184103,
            e0234: -1.1410388704917693,
            e1234: 1.558643354969702,
        };
        let r = lib::gp_plane_motor(a0, a1);
        check("gp_plane_motor", "s", r.s, 0.0, 1.0);
        check("gp_plane_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_plane_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_plane_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_plane_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_plane_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_plane_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_plane_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_plane_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_plane_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_plane_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_plane_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_plane_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_plane_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_plane_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_plane_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.9851057622628442,
            e02: -0.6948460007449324,
            e03: -0.37700297403379734,
            e04: 1.6095312725960444,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.2835201446104676,
            e01: -0.4764725279406308,
            e02: -0.15184159979634135,
            e03: 0.6012192288921632,
            e04: -0.1392205003938824,
            e12: -0.23475671548661337,
            e13: 0.4431254897217103,
            e14: -1.111208346574903,
            e23: -0.19859996991974696,
            e24: 0.23588124793574952,
            e34: -0.7499272220104057,
            e0123: 2.2029496586320407,
            e0124: 1.018150182723549,
            e0134: -2.0509357633937424,
            e0234: 3.042985350923907,
            e1234: -0.2580012170725177,
        };
        let r = lib::gp_plane_motor(a0, a1);
        check("gp_plane_motor", "s", r.s, 0.0, 2.071761774947);
        check(
            "gp_plane_motor",
            "e01",
            r.e01,
            2.071761774947,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e02",
            r.e02,
            -0.02626799270537,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e03",
            r.e03,
            1.01539017523,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e04",
            r.e04,
            0.757146857352,
            2.071761774947,
        );
        check("gp_plane_motor", "e12", r.e12, 0.0, 2.071761774947);
        check("gp_plane_motor", "e13", r.e13, 0.0, 2.071761774947);
        check("gp_plane_motor", "e14", r.e14, 0.0, 2.071761774947);
        check("gp_plane_motor", "e23", r.e23, 0.0, 2.071761774947);
        check("gp_plane_motor", "e24", r.e24, 0.0, 2.071761774947);
        check("gp_plane_motor", "e34", r.e34, 0.0, 2.071761774947);
        check(
            "gp_plane_motor",
            "e0123",
            r.e0123,
            1.007310956273,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e0124",
            r.e0124,
            -1.28506770105,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e0134",
            r.e0134,
            0.8537819957717,
            2.071761774947,
        );
        check(
            "gp_plane_motor",
            "e0234",
            r.e0234,
            0.5445174863408,
            2.071761774947,
        );
        check("gp_plane_motor", "e1234", r.e1234, 0.0, 2.071761774947);
    }
}

#[test]
fn gp_line_hyperplane_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.36508099087997403,
            e1: -0.05774976478278503,
            e2: -0.7374123971160086,
            e3: 1.146808211086124,
            e4: -0.1904797297314407,
        };
        let r = lib::gp_line_hyperplane(a0, a1);
        check("gp_line_hyperplane", "s", r.s, 0.0, 1.0);
        check("gp_line_hyperplane", "e01", r.e01, 0.0, 1.0);
        check("gp_line_hyperplane", "e02", r.e02, 0.0, 1.0);
        check("gp_line_hyperplane", "e03", r.e03, 0.0, 1.0);
        check("gp_line_hyperplane", "e04", r.e04, 0.0, 1.0);
        check("gp_line_hyperplane", "e12", r.e12, 0.0, 1.0);
        check("gp_line_hyperplane", "e13", r.e13, 0.0, 1.0);
        check("gp_line_hyperplane", "e14", r.e14, 0.0, 1.0);
        check("gp_line_hyperplane", "e23", r.e23, 0.0, 1.0);
        check("gp_line_hyperplane", "e24", r.e24, 0.0, 1.0);
        check("gp_line_hyperplane", "e34", r.e34, 0.0, 1.0);
        check("gp_line_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_line_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_line_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_line_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_line_hyperplane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -1.1809335263919447,
            e013: -0.5597492193661883,
            e014: -0.5909090821503342,
            e023: 0.6842005661775719,
            e024: 1.1702649429677736,
            e034: -1.9662259129865012,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.618126716169069,
            e1: -1.3179292715029267,
            e2: -0.30209815969119214,
            e3: -0.8861175461580497,
            e4: -0.7419664257419452,
        };
        let r = lib::gp_line_hyperplane(a0, a1);
        check("gp_line_hyperplane", "s", r.s, 0.0, 3.030966285817);
        check(
            "gp_line_hyperplane",
            "e01",
            r.e01,
            1.291196149391,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e02",
            r.e02,
            -3.030966285817,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e03",
            r.e03,
            0.9278594638581,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e04",
            r.e04,
            -2.167548771749,
            3.030966285817,
        );
        check("gp_line_hyperplane", "e12", r.e12, 0.0, 3.030966285817);
        check("gp_line_hyperplane", "e13", r.e13, 0.0, 3.030966285817);
        check("gp_line_hyperplane", "e14", r.e14, 0.0, 3.030966285817);
        check("gp_line_hyperplane", "e23", r.e23, 0.0, 3.030966285817);
        check("gp_line_hyperplane", "e24", r.e24, 0.0, 3.030966285817);
        check("gp_line_hyperplane", "e34", r.e34, 0.0, 3.030966285817);
        check(
            "gp_line_hyperplane",
            "e0123",
            r.e0123,
            -0.0243812442212,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e0124",
            r.e0124,
            -0.8446259423975,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e0134",
            r.e0134,
            2.48304690684,
            3.030966285817,
        );
        check(
            "gp_line_hyperplane",
            "e0234",
            r.e0234,
            1.12333168089,
            3.030966285817,
        );
        check("gp_line_hyperplane", "e1234", r.e1234, 0.0, 3.030966285817);
    }
}

#[test]
fn gp_line_plane_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.055629567226838955,
            e02: -0.22902763228054362,
            e03: 2.5960457105134616,
            e04: 1.337524587794989,
            e12: 0.9475837014653679,
            e13: 0.4574434568976464,
            e14: 0.09422186337224141,
            e23: 0.5079074582625636,
            e24: -0.6324962859184369,
            e34: -0.7722878797314315,
        };
        let r = lib::gp_line_plane(a0, a1);
        check("gp_line_plane", "e0", r.e0, 0.0, 1.0);
        check("gp_line_plane", "e1", r.e1, 0.0, 1.0);
        check("gp_line_plane", "e2", r.e2, 0.0, 1.0);
        check("gp_line_plane", "e3", r.e3, 0.0, 1.0);
        check("gp_line_plane", "e4", r.e4, 0.0, 1.0);
        check("gp_line_plane", "e012", r.e012, 0.0, 1.0);
        check("gp_line_plane", "e013", r.e013, 0.0, 1.0);
        check("gp_line_plane", "e014", r.e014, 0.0, 1.0);
        check("gp_line_plane", "e023", r.e023, 0.0, 1.0);
        check("gp_line_plane", "e024", r.e024, 0.0, 1.0);
        check("gp_line_plane", "e034", r.e034, 0.0, 1.0);
        check("gp_line_plane", "e123", r.e123, 0.0, 1.0);
        check("gp_line_plane", "e124", r.e124, 0.0, 1.0);
        check("gp_line_plane", "e134", r.e134, 0.0, 1.0);
        check("gp_line_plane", "e234", r.e234, 0.0, 1.0);
        check("gp_line_plane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.9028718098587242,
            e013: 0.42789774840090233,
            e014: -0.5699698185408464,
            e023: 0.08538433112790901,
            e024: 1.2405364948690278,
            e034: -0.12578665617161197,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -2.193690836311785,
            e02: 0.6506071449384468,
            e03: 1.8909047658152087,
            e04: 0.43390648527931075,
            e12: 2.0614898114120654,
            e13: -0.13885051492884698,
            e14: 0.7891953194559399,
            e23: -0.14828041918169907,
            e24: 0.29105182176796796,
            e34: -1.511258605242727,
        };
        let r = lib::gp_line_plane(a0, a1);
        check("gp_line_plane", "e0", r.e0, 1.831996623807, 3.484265526355);
        check("gp_line_plane", "e1", r.e1, 0.0, 3.484265526355);
        check("gp_line_plane", "e2", r.e2, 0.0, 3.484265526355);
        check("gp_line_plane", "e3", r.e3, 0.0, 3.484265526355);
        check("gp_line_plane", "e4", r.e4, 0.0, 3.484265526355);
        check(
            "gp_line_plane",
            "e012",
            r.e012,
            1.19650954856,
            3.484265526355,
        );
        check(
            "gp_line_plane",
            "e013",
            r.e013,
            -1.00278275154,
            3.484265526355,
        );
        check(
            "gp_line_plane",
            "e014",
            r.e014,
            -3.484265526355,
            3.484265526355,
        );
        check(
            "gp_line_plane",
            "e023",
            r.e023,
            2.594903650497,
            3.484265526355,
        );
        check(
            "gp_line_plane",
            "e024",
            r.e024,
            -0.6101342705997,
            3.484265526355,
        );
        check(
            "gp_line_plane",
            "e034",
            r.e034,
            -0.46735283404,
            3.484265526355,
        );
        check("gp_line_plane", "e123", r.e123, 0.0, 3.484265526355);
        check("gp_line_plane", "e124", r.e124, 0.0, 3.484265526355);
        check("gp_line_plane", "e134", r.e134, 0.0, 3.484265526355);
        check("gp_line_plane", "e234", r.e234, 0.0, 3.484265526355);
        check(
            "gp_line_plane",
            "e01234",
            r.e01234,
            1.304773871964,
            3.484265526355,
        );
    }
}

#[test]
fn gp_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.9330603991422325,
            e013: -1.5980118398013028,
            e014: 1.0809703446555399,
            e023: 0.45453049448348276,
            e024: -1.2887434056426095,
            e034: 1.090805408743304,
            e123: -1.4685795589531934,
            e124: 0.8080833581391788,
            e134: -1.21076607062922,
            e234: -0.6951146825306335,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 1.0);
        check("gp_line_line", "e01", r.e01, 0.0, 1.0);
        check("gp_line_line", "e02", r.e02, 0.0, 1.0);
        check("gp_line_line", "e03", r.e03, 0.0, 1.0);
        check("gp_line_line", "e04", r.e04, 0.0, 1.0);
        check("gp_line_line", "e12", r.e12, 0.0, 1.0);
        check("gp_line_line", "e13", r.e13, 0.0, 1.0);
        check("gp_line_line", "e14", r.e14, 0.0, 1.0);
        check("gp_line_line", "e23", r.e23, 0.0, 1.0);
        check("gp_line_line", "e24", r.e24, 0.0, 1.0);
        check("gp_line_line", "e34", r.e34, 0.0, 1.0);
        check("gp_line_line", "e0123", r.e0123, 0.0, 1.0);
        check("gp_line_line", "e0124", r.e0124, 0.0, 1.0);
        check("gp_line_line", "e0134", r.e0134, 0.0, 1.0);
        check("gp_line_line", "e0234", r.e0234, 0.0, 1.0);
        check("gp_line_line", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.5229899218949433,
            e013: 1.0371261591981982,
            e014: 0.8465815132821141,
            e023: -1.3166963730147025,
            e024: 0.4858048508200823,
            e034: -0.4643792673297007,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: -1.3074214650074216,
            e013: 2.5092815504368593,
            e014: -0.13036228389910223,
            e023: 2.196797402004598,
            e024: -0.06174628902783518,
            e034: 0.7911443553248895,
            e123: 0.5782553204229752,
            e124: 0.06424559536281921,
            e134: -0.24769624249158706,
            e234: 0.48322449715821797,
        };
        let r = lib::gp_line_line(a0, a1);
        check("gp_line_line", "s", r.s, 0.0, 1.0);
        check("gp_line_line", "e01", r.e01, 0.6151508615977, 1.0);
        check("gp_line_line", "e02", r.e02, 0.8785122907963, 1.0);
        check("gp_line_line", "e03", r.e03, 0.3274794498151, 1.0);
        check("gp_line_line", "e04", r.e04, 0.9267519942841, 1.0);
        check("gp_line_line", "e12", r.e12, 0.0, 1.0);
        check("gp_line_line", "e13", r.e13, 0.0, 1.0);
        check("gp_line_line", "e14", r.e14, 0.0, 1.0);
        check("gp_line_line", "e23", r.e23, 0.0, 1.0);
        check("gp_line_line", "e24", r.e24, 0.0, 1.0);
        check("gp_line_line", "e34", r.e34, 0.0, 1.0);
        check("gp_line_line", "e0123", r.e0123, 0.4995866396878, 1.0);
        check("gp_line_line", "e0124", r.e0124, 0.09350575935738, 1.0);
        check("gp_line_line", "e0134", r.e0134, 0.1127896400439, 1.0);
        check("gp_line_line", "e0234", r.e0234, -0.5524521151774, 1.0);
        check("gp_line_line", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.3126082225987317,
            e0124: 0.3975905084669906,
            e0134: -0.40137637537773985,
            e0234: 0.9200071576825226,
            e1234: 1.353044438253672,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.0);
        check("gp_line_point", "e1", r.e1, 0.0, 1.0);
        check("gp_line_point", "e2", r.e2, 0.0, 1.0);
        check("gp_line_point", "e3", r.e3, 0.0, 1.0);
        check("gp_line_point", "e4", r.e4, 0.0, 1.0);
        check("gp_line_point", "e012", r.e012, 0.0, 1.0);
        check("gp_line_point", "e013", r.e013, 0.0, 1.0);
        check("gp_line_point", "e014", r.e014, 0.0, 1.0);
        check("gp_line_point", "e023", r.e023, 0.0, 1.0);
        check("gp_line_point", "e024", r.e024, 0.0, 1.0);
        check("gp_line_point", "e034", r.e034, 0.0, 1.0);
        check("gp_line_point", "e123", r.e123, 0.0, 1.0);
        check("gp_line_point", "e124", r.e124, 0.0, 1.0);
        check("gp_line_point", "e134", r.e134, 0.0, 1.0);
        check("gp_line_point", "e234", r.e234, 0.0, 1.0);
        check("gp_line_point", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.9060726333711745,
            e013: -0.8446694507604637,
            e014: 0.8748211074665757,
            e023: -1.8886594264918362,
            e024: 1.5268669754856936,
            e034: 0.023128843889949836,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.1795075541348043,
            e0124: -0.4787351922058807,
            e0134: 3.1083993966008077,
            e0234: -0.6120079635803489,
            e1234: -0.7287781164607805,
        };
        let r = lib::gp_line_point(a0, a1);
        check("gp_line_point", "e0", r.e0, 0.0, 1.376413659475);
        check("gp_line_point", "e1", r.e1, 0.0, 1.376413659475);
        check("gp_line_point", "e2", r.e2, 0.0, 1.376413659475);
        check("gp_line_point", "e3", r.e3, 0.0, 1.376413659475);
        check("gp_line_point", "e4", r.e4, 0.0, 1.376413659475);
        check(
            "gp_line_point",
            "e012",
            r.e012,
            0.01685579528603,
            1.376413659475,
        );
        check(
            "gp_line_point",
            "e013",
            r.e013,
            -1.112747238481,
            1.376413659475,
        );
        check(
            "gp_line_point",
            "e014",
            r.e014,
            -1.376413659475,
            1.376413659475,
        );
        check(
            "gp_line_point",
            "e023",
            r.e023,
            0.6375504789396,
            1.376413659475,
        );
        check(
            "gp_line_point",
            "e024",
            r.e024,
            0.6155766113572,
            1.376413659475,
        );
        check(
            "gp_line_point",
            "e034",
            r.e034,
            0.6603259071249,
            1.376413659475,
        );
        check("gp_line_point", "e123", r.e123, 0.0, 1.376413659475);
        check("gp_line_point", "e124", r.e124, 0.0, 1.376413659475);
        check("gp_line_point", "e134", r.e134, 0.0, 1.376413659475);
        check("gp_line_point", "e234", r.e234, 0.0, 1.376413659475);
        check("gp_line_point", "e01234", r.e01234, 0.0, 1.376413659475);
    }
}

#[test]
fn gp_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.8140069086881003,
            e0124: -1.0425357000008029,
            e0134: -0.9132648572621005,
            e0234: 0.43613913622765565,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_line_direction", "e4", r.e4, 0.0, 1.0);
        check("gp_line_direction", "e012", r.e012, 0.0, 1.0);
        check("gp_line_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_line_direction", "e014", r.e014, 0.0, 1.0);
        check("gp_line_direction", "e023", r.e023, 0.0, 1.0);
        check("gp_line_direction", "e024", r.e024, 0.0, 1.0);
        check("gp_line_direction", "e034", r.e034, 0.0, 1.0);
        check("gp_line_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_line_direction", "e124", r.e124, 0.0, 1.0);
        check("gp_line_direction", "e134", r.e134, 0.0, 1.0);
        check("gp_line_direction", "e234", r.e234, 0.0, 1.0);
        check("gp_line_direction", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.5491677642878505,
            e013: -0.30015504339049837,
            e014: -0.4864493600227627,
            e023: -0.4935855280120249,
            e024: 0.3767647031554728,
            e034: 0.31982968657732624,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.5472684249391053,
            e0124: -1.5020350607974386,
            e0134: -0.5511558069701435,
            e0234: -0.542923985759381,
        };
        let r = lib::gp_line_direction(a0, a1);
        check("gp_line_direction", "e0", r.e0, 0.0, 1.0);
        check("gp_line_direction", "e1", r.e1, 0.0, 1.0);
        check("gp_line_direction", "e2", r.e2, 0.0, 1.0);
        check("gp_line_direction", "e3", r.e3, 0.0, 1.0);
        check("gp_line_direction", "e4", r.e4, 0.0, 1.0);
        check("gp_line_direction", "e012", r.e012, 0.0, 1.0);
        check("gp_line_direction", "e013", r.e013, 0.0, 1.0);
        check("gp_line_direction", "e014", r.e014, 0.0, 1.0);
        check("gp_line_direction", "e023", r.e023, 0.0, 1.0);
        check("gp_line_direction", "e024", r.e024, 0.0, 1.0);
        check("gp_line_direction", "e034", r.e034, 0.0, 1.0);
        check("gp_line_direction", "e123", r.e123, 0.0, 1.0);
        check("gp_line_direction", "e124", r.e124, 0.0, 1.0);
        check("gp_line_direction", "e134", r.e134, 0.0, 1.0);
        check("gp_line_direction", "e234", r.e234, 0.0, 1.0);
        check("gp_line_direction", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.7708005770156655,
            e12: -0.691074167157041,
            e13: -0.12310469759531817,
            e14: -0.2363031529684669,
            e23: 1.014014162072166,
            e24: 0.806302871784159,
            e34: 1.3259086269970628,
            e1234: 0.20864145996379901,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check("gp_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("gp_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("gp_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("gp_line_rotor", "e3", r.e3, 0.0, 1.0);
        check("gp_line_rotor", "e4", r.e4, 0.0, 1.0);
        check("gp_line_rotor", "e012", r.e012, 0.0, 1.0);
        check("gp_line_rotor", "e013", r.e013, 0.0, 1.0);
        check("gp_line_rotor", "e014", r.e014, 0.0, 1.0);
        check("gp_line_rotor", "e023", r.e023, 0.0, 1.0);
        check("gp_line_rotor", "e024", r.e024, 0.0, 1.0);
        check("gp_line_rotor", "e034", r.e034, 0.0, 1.0);
        check("gp_line_rotor", "e123", r.e123, 0.0, 1.0);
        check("gp_line_rotor", "e124", r.e124, 0.0, 1.0);
        check("gp_line_rotor", "e134", r.e134, 0.0, 1.0);
        check("gp_line_rotor", "e234", r.e234, 0.0, 1.0);
        check("gp_line_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 2.0556172293140573,
            e013: -1.125266665411145,
            e014: -1.6814768854334352,
            e023: 0.11952626097891038,
            e024: -0.16064773283816144,
            e034: 1.7413373700016146,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.7629420098009675,
            e12: 1.073404207898971,
            e13: -0.12399237915359268,
            e14: 1.1639501740456006,
            e23: 0.610462474668002,
            e24: -1.3757521308489309,
            e34: -0.2478439962223428,
            e1234: 1.8852135243311825,
        };
        let r = lib::gp_line_rotor(a0, a1);
        check(
            "gp_line_rotor",
            "e0",
            r.e0,
            -0.2512751066286,
            7.534118222712,
        );
        check("gp_line_rotor", "e1", r.e1, 0.0, 7.534118222712);
        check("gp_line_rotor", "e2", r.e2, 0.0, 7.534118222712);
        check("gp_line_rotor", "e3", r.e3, 0.0, 7.534118222712);
        check("gp_line_rotor", "e4", r.e4, 0.0, 7.534118222712);
        check(
            "gp_line_rotor",
            "e012",
            r.e012,
            -3.542644656983,
            7.534118222712,
        );
        check(
            "gp_line_rotor",
            "e013",
            r.e013,
            1.575294683462,
            7.534118222712,
        );
        check(
            "gp_line_rotor",
            "e014",
            r.e014,
            -3.66897855855,
            7.534118222712,
        );
        check(
            "gp_line_rotor",
            "e023",
            r.e023,
            -0.1273147051216,
            7.534118222712,
        );
        check(
            "gp_line_rotor",
            "e024",
            r.e024,
            -7.534118222712,
            7.534118222712,
        );
        check(
            "gp_line_rotor",
            "e034",
            r.e034,
            -0.9621242224749,
            7.534118222712,
        );
        check("gp_line_rotor", "e123", r.e123, 0.0, 7.534118222712);
        check("gp_line_rotor", "e124", r.e124, 0.0, 7.534118222712);
        check("gp_line_rotor", "e134", r.e134, 0.0, 7.534118222712);
        check("gp_line_rotor", "e234", r.e234, 0.0, 7.534118222712);
        check(
            "gp_line_rotor",
            "e01234",
            r.e01234,
            -1.095676564107,
            7.534118222712,
        );
    }
}

#[test]
fn gp_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.625509055869294,
            e01: 0.11419193319187075,
            e02: -0.37777633992574855,
            e03: 0.3628352402091786,
            e04: 0.4213747759831058,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "e0", r.e0, 0.0, 1.0);
        check("gp_line_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_line_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_line_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_line_translator", "e4", r.e4, 0.0, 1.0);
        check("gp_line_translator", "e012", r.e012, 0.0, 1.0);
        check("gp_line_translator", "e013", r.e013, 0.0, 1.0);
        check("gp_line_translator", "e014", r.e014, 0.0, 1.0);
        check("gp_line_translator", "e023", r.e023, 0.0, 1.0);
        check("gp_line_translator", "e024", r.e024, 0.0, 1.0);
        check("gp_line_translator", "e034", r.e034, 0.0, 1.0);
        check("gp_line_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_line_translator", "e124", r.e124, 0.0, 1.0);
        check("gp_line_translator", "e134", r.e134, 0.0, 1.0);
        check("gp_line_translator", "e234", r.e234, 0.0, 1.0);
        check("gp_line_translator", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -1.1704941312720674,
            e013: -0.4715875390696856,
            e014: -0.008853905042861493,
            e023: -0.700319022261015,
            e024: 0.6953223868672846,
            e034: -0.34538441506313217,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.48516553212768204,
            e01: 1.320255251725985,
            e02: 0.5483967729077545,
            e03: 0.674308916870072,
            e04: -0.8350366003308333,
        };
        let r = lib::gp_line_translator(a0, a1);
        check("gp_line_translator", "e0", r.e0, 0.0, 1.0);
        check("gp_line_translator", "e1", r.e1, 0.0, 1.0);
        check("gp_line_translator", "e2", r.e2, 0.0, 1.0);
        check("gp_line_translator", "e3", r.e3, 0.0, 1.0);
        check("gp_line_translator", "e4", r.e4, 0.0, 1.0);
        check("gp_line_translator", "e012", r.e012, 0.5678834080509, 1.0);
        check("gp_line_translator", "e013", r.e013, 0.2287980193375, 1.0);
        check("gp_line_translator", "e014", r.e014, 0.004295609551528, 1.0);
        check("gp_line_translator", "e023", r.e023, 0.3397706510944, 1.0);
        check("gp_line_translator", "e024", r.e024, -0.3373464558248, 1.0);
        check("gp_line_translator", "e034", r.e034, 0.1675686135227, 1.0);
        check("gp_line_translator", "e123", r.e123, 0.0, 1.0);
        check("gp_line_translator", "e124", r.e124, 0.0, 1.0);
        check("gp_line_translator", "e134", r.e134, 0.0, 1.0);
        check("gp_line_translator", "e234", r.e234, 0.0, 1.0);
        check("gp_line_translator", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.21273972819730969,
            e01: -0.7499429104654565,
            e02: 1.7247350479702785,
            e03: -0.5825459986708662,
            e04: -0.36232116540801723,
            e12: 0.5616893360160518,
            e13: -1.4821048939584225,
            e14: 1.156119376383656,
            e23: -0.7240590306507827,
            e24: 0.39671342909781515,
            e34: -0.2787115359293982,
            e0123: 0.5412030288397436,
            e0124: -0.7455350982408006,
            e0134: 0.03399304102143814,
            e0234: 0.384656869654324,
            e1234: 0.021542304097246265,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "e0", r.e0, 0.0, 1.0);
        check("gp_line_motor", "e1", r.e1, 0.0, 1.0);
        check("gp_line_motor", "e2", r.e2, 0.0, 1.0);
        check("gp_line_motor", "e3", r.e3, 0.0, 1.0);
        check("gp_line_motor", "e4", r.e4, 0.0, 1.0);
        check("gp_line_motor", "e012", r.e012, 0.0, 1.0);
        check("gp_line_motor", "e013", r.e013, 0.0, 1.0);
        check("gp_line_motor", "e014", r.e014, 0.0, 1.0);
        check("gp_line_motor", "e023", r.e023, 0.0, 1.0);
        check("gp_line_motor", "e024", r.e024, 0.0, 1.0);
        check("gp_line_motor", "e034", r.e034, 0.0, 1.0);
        check("gp_line_motor", "e123", r.e123, 0.0, 1.0);
        check("gp_line_motor", "e124", r.e124, 0.0, 1.0);
        check("gp_line_motor", "e134", r.e134, 0.0, 1.0);
        check("gp_line_motor", "e234", r.e234, 0.0, 1.0);
        check("gp_line_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.6617705366180268,
            e013: -0.39681408174745786,
            e014: -0.1260036276531023,
            e023: 0.3978363721134657,
            e024: -1.3925428254104373,
            e034: -0.06785733391307074,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.8696704309704048,
            e01: -0.10941866048593889,
            e02: 1.8544446811850406,
            e03: 0.3612150504427616,
            e04: -0.0184634559795957,
            e12: 1.8052176912566642,
            e13: 0.3205784973229579,
            e14: -0.20238113981099462,
            e23: 0.17386700837031618,
            e24: 1.4511740221067995,
            e34: 0.6234409650998085,
            e0123: 0.5806376891445293,
            e0124: -0.9435301979086027,
            e0134: 1.1934491261687854,
            e0234: 1.5044442402002827,
            e1234: -0.8856331383551901,
        };
        let r = lib::gp_line_motor(a0, a1);
        check("gp_line_motor", "e0", r.e0, 3.290305579324, 3.290305579324);
        check("gp_line_motor", "e1", r.e1, 0.0, 3.290305579324);
        check("gp_line_motor", "e2", r.e2, 0.0, 3.290305579324);
        check("gp_line_motor", "e3", r.e3, 0.0, 3.290305579324);
        check("gp_line_motor", "e4", r.e4, 0.0, 3.290305579324);
        check(
            "gp_line_motor",
            "e012",
            r.e012,
            1.176633823199,
            3.290305579324,
        );
        check(
            "gp_line_motor",
            "e013",
            r.e013,
            0.8374270934687,
            3.290305579324,
        );
        check(
            "gp_line_motor",
            "e014",
            r.e014,
            1.789780884928,
            3.290305579324,
        );
        check(
            "gp_line_motor",
            "e023",
            r.e023,
            -0.1920704708702,
            3.290305579324,
        );
        check(
            "gp_line_motor",
            "e024",
            r.e024,
            1.460916809811,
            3.290305579324,
        );
        check(
            "gp_line_motor",
            "e034",
            r.e034,
            -1.467221203497,
            3.290305579324,
        );
        check("gp_line_motor", "e123", r.e123, 0.0, 3.290305579324);
        check("gp_line_motor", "e124", r.e124, 0.0, 3.290305579324);
        check("gp_line_motor", "e134", r.e134, 0.0, 3.290305579324);
        check("gp_line_motor", "e234", r.e234, 0.0, 3.290305579324);
        check(
            "gp_line_motor",
            "e01234",
            r.e01234,
            0.3847709995504,
            3.290305579324,
        );
    }
}

#[test]
fn gp_point_hyperplane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.0299236540706205,
            e1: -0.5526472553945174,
            e2: 2.3166578011806727,
            e3: -1.8701990435183795,
            e4: 0.6363820889892103,
        };
        let r = lib::gp_point_hyperplane(a0, a1);
        check("gp_point_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_point_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_point_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_point_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_point_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_point_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_point_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_point_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_point_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_point_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_point_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_point_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_point_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_point_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_point_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_point_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.669703093243234,
            e0124: -1.3808920869881551,
            e0134: 0.027559362902438024,
            e0234: -0.3610491201894633,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.04906456568993977,
            e1: 0.8565403674447593,
            e2: -0.4336884673838544,
            e3: 0.15676057141869507,
            e4: 1.1313177832748877,
        };
        let r = lib::gp_point_hyperplane(a0, a1);
        check("gp_point_hyperplane", "e0", r.e0, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e1", r.e1, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e2", r.e2, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e3", r.e3, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e4", r.e4, 0.0, 1.667210814371);
        check(
            "gp_point_hyperplane",
            "e012",
            r.e012,
            -1.667210814371,
            1.667210814371,
        );
        check(
            "gp_point_hyperplane",
            "e013",
            r.e013,
            -0.2592641107636,
            1.667210814371,
        );
        check(
            "gp_point_hyperplane",
            "e014",
            r.e014,
            -0.6031971943049,
            1.667210814371,
        );
        check(
            "gp_point_hyperplane",
            "e023",
            r.e023,
            -0.9820890238715,
            1.667210814371,
        );
        check(
            "gp_point_hyperplane",
            "e024",
            r.e024,
            -1.126191549199,
            1.667210814371,
        );
        check(
            "gp_point_hyperplane",
            "e034",
            r.e034,
            0.1801885464123,
            1.667210814371,
        );
        check("gp_point_hyperplane", "e123", r.e123, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e124", r.e124, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e134", r.e134, 0.0, 1.667210814371);
        check("gp_point_hyperplane", "e234", r.e234, 0.0, 1.667210814371);
        check(
            "gp_point_hyperplane",
            "e01234",
            r.e01234,
            -0.243876618063,
            1.667210814371,
        );
    }
}

#[test]
fn gp_point_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.632980531014788,
            e02: 0.7044002013679326,
            e03: 0.007541438010767163,
            e04: -0.5218488834192798,
            e12: -0.5795235666498816,
            e13: 0.02262063259907734,
            e14: -0.19395836156009297,
            e23: -1.487925850217479,
            e24: -1.5670247544316462,
            e34: -2.0508073627077796,
        };
        let r = lib::gp_point_plane(a0, a1);
        check("gp_point_plane", "s", r.s, 0.0, 1.0);
        check("gp_point_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_point_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_point_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_point_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_point_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_point_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_point_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_point_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_point_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_point_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_point_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_point_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_point_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_point_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_point_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.4888525557779855,
            e0124: -1.2408645215115528,
            e0134: 1.2822322294404336,
            e0234: -1.2001941890560905,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.4064999899549186,
            e02: 0.2705641713610406,
            e03: -2.2920477651776863,
            e04: 1.123770544808857,
            e12: -0.04551674740900365,
            e13: -1.5927039973306545,
            e14: -0.131433644658098,
            e23: -0.6516891782346614,
            e24: -0.2255138888173891,
            e34: 0.05890267361819775,
        };
        let r = lib::gp_point_plane(a0, a1);
        check("gp_point_plane", "s", r.s, 0.0, 2.775965672933);
        check(
            "gp_point_plane",
            "e01",
            r.e01,
            -0.03677916990219,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e02",
            r.e02,
            -0.5448114265073,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e03",
            r.e03,
            0.1243829819982,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e04",
            r.e04,
            1.203582715554,
            2.775965672933,
        );
        check("gp_point_plane", "e12", r.e12, 0.0, 2.775965672933);
        check("gp_point_plane", "e13", r.e13, 0.0, 2.775965672933);
        check("gp_point_plane", "e14", r.e14, 0.0, 2.775965672933);
        check("gp_point_plane", "e23", r.e23, 0.0, 2.775965672933);
        check("gp_point_plane", "e24", r.e24, 0.0, 2.775965672933);
        check("gp_point_plane", "e34", r.e34, 0.0, 2.775965672933);
        check(
            "gp_point_plane",
            "e0123",
            r.e0123,
            -0.3738168350782,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e0124",
            r.e0124,
            2.775965672933,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e0134",
            r.e0134,
            0.8642720854912,
            2.775965672933,
        );
        check(
            "gp_point_plane",
            "e0234",
            r.e0234,
            -2.098944597171,
            2.775965672933,
        );
        check("gp_point_plane", "e1234", r.e1234, 0.0, 2.775965672933);
    }
}

#[test]
fn gp_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -1.3807130349311565,
            e013: -0.6093104920725773,
            e014: 0.3863334834359435,
            e023: -1.445316807898111,
            e024: -2.48941374617676,
            e034: -0.3637221757494484,
            e123: -1.6592582656402926,
            e124: 0.23372534764810649,
            e134: 0.6090489149727074,
            e234: 0.5824189738545017,
        };
        let r = lib::gp_point_line(a0, a1);
        check("gp_point_line", "e0", r.e0, 0.0, 1.0);
        check("gp_point_line", "e1", r.e1, 0.0, 1.0);
        check("gp_point_line", "e2", r.e2, 0.0, 1.0);
        check("gp_point_line", "e3", r.e3, 0.0, 1.0);
        check("gp_point_line", "e4", r.e4, 0.0, 1.0);
        check("gp_point_line", "e012", r.e012, 0.0, 1.0);
        check("gp_point_line", "e013", r.e013, 0.0, 1.0);
        check("gp_point_line", "e014", r.e014, 0.0, 1.0);
        check("gp_point_line", "e023", r.e023, 0.0, 1.0);
        check("gp_point_line", "e024", r.e024, 0.0, 1.0);
        check("gp_point_line", "e034", r.e034, 0.0, 1.0);
        check("gp_point_line", "e123", r.e123, 0.0, 1.0);
        check("gp_point_line", "e124", r.e124, 0.0, 1.0);
        check("gp_point_line", "e134", r.e134, 0.0, 1.0);
        check("gp_point_line", "e234", r.e234, 0.0, 1.0);
        check("gp_point_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.7376339893946581,
            e0124: -0.3441583814862354,
            e0134: 0.94773588997808,
            e0234: 0.4491609557107411,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.5216979816486141,
            e013: 0.44086461826420753,
            e014: -1.02330783796552,
            e023: -1.0308260541513117,
            e024: -1.0851294795740114,
            e034: 0.8537575149935265,
            e123: -0.08113596872326573,
            e124: -0.7390871767105955,
            e134: -1.3831416435868036,
            e234: -0.6002839059680071,
        };
        let r = lib::gp_point_line(a0, a1);
        check("gp_point_line", "e0", r.e0, 1.385962671232, 1.385962671232);
        check("gp_point_line", "e1", r.e1, 0.0, 1.385962671232);
        check("gp_point_line", "e2", r.e2, 0.0, 1.385962671232);
        check("gp_point_line", "e3", r.e3, 0.0, 1.385962671232);
        check("gp_point_line", "e4", r.e4, 0.0, 1.385962671232);
        check(
            "gp_point_line",
            "e012",
            r.e012,
            -0.05234262065467,
            1.385962671232,
        );
        check(
            "gp_point_line",
            "e013",
            r.e013,
            0.5385618401551,
            1.385962671232,
        );
        check(
            "gp_point_line",
            "e014",
            r.e014,
            0.4063467030743,
            1.385962671232,
        );
        check(
            "gp_point_line",
            "e023",
            r.e023,
            -1.176479232614,
            1.385962671232,
        );
        check(
            "gp_point_line",
            "e024",
            r.e024,
            -0.9433568189296,
            1.385962671232,
        );
        check(
            "gp_point_line",
            "e034",
            r.e034,
            0.5730994463436,
            1.385962671232,
        );
        check("gp_point_line", "e123", r.e123, 0.0, 1.385962671232);
        check("gp_point_line", "e124", r.e124, 0.0, 1.385962671232);
        check("gp_point_line", "e134", r.e134, 0.0, 1.385962671232);
        check("gp_point_line", "e234", r.e234, 0.0, 1.385962671232);
        check("gp_point_line", "e01234", r.e01234, 0.0, 1.385962671232);
    }
}

#[test]
fn gp_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.7638032892256396,
            e0124: 0.5971613951879846,
            e0134: 1.14258584524226,
            e0234: 1.114731631826801,
            e1234: 0.840315454894477,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, 0.0, 1.0);
        check("gp_point_point", "e02", r.e02, 0.0, 1.0);
        check("gp_point_point", "e03", r.e03, 0.0, 1.0);
        check("gp_point_point", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.6092904294091431,
            e0124: 1.0707995767718,
            e0134: 0.4638641781520698,
            e0234: 0.023233815137325812,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.44966769773381265,
            e0124: -0.4427522919639453,
            e0134: 1.1478851973133783,
            e0234: -1.4444715825777317,
            e1234: -0.42541512916437124,
        };
        let r = lib::gp_point_point(a0, a1);
        check("gp_point_point", "s", r.s, 0.0, 1.0);
        check("gp_point_point", "e01", r.e01, -0.009884016467627, 1.0);
        check("gp_point_point", "e02", r.e02, 0.1973348392633, 1.0);
        check("gp_point_point", "e03", r.e03, -0.4555343402615, 1.0);
        check("gp_point_point", "e04", r.e04, -0.2592013667257, 1.0);
    }
}

#[test]
fn gp_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.14466109059833826,
            e0124: -1.697586033841972,
            e0134: -0.5717358801024194,
            e0234: 0.3576034542945467,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "s", r.s, 0.0, 1.0);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_point_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_point_direction", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 1.4705817594367232,
            e0124: -0.7545249058815762,
            e0134: 1.6188240312910696,
            e0234: -0.06183296826399306,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.0764958865157601,
            e0124: 0.6915070546297484,
            e0134: 0.0034481567698313345,
            e0234: 1.4256060692324928,
        };
        let r = lib::gp_point_direction(a0, a1);
        check("gp_point_direction", "s", r.s, 0.0, 1.0);
        check("gp_point_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_point_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_point_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_point_direction", "e04", r.e04, 0.0, 1.0);
    }
}

#[test]
fn gp_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.4344361278923764,
            e12: 0.4731427812129529,
            e13: -0.2826027168483651,
            e14: -0.18598487675129355,
            e23: -0.19168871494362366,
            e24: -0.7535924561688242,
            e34: 0.5765188864532701,
            e1234: -0.2119833224163342,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "s", r.s, 0.0, 1.0);
        check("gp_point_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_point_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_point_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_point_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_point_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_point_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_point_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_point_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_point_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_point_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_point_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_point_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_point_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_point_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_point_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.22521270848815483,
            e0124: -1.0117928902558377,
            e0134: 0.7084790255788637,
            e0234: 0.6946229729376037,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.15903956938640632,
            e12: -0.21038469254339598,
            e13: 0.07876496537359937,
            e14: -0.002363712874447332,
            e23: 1.0747598729006773,
            e24: 0.6600369645041965,
            e34: -1.5848473945258714,
            e1234: -2.0300466491002576,
        };
        let r = lib::gp_point_rotor(a0, a1);
        check("gp_point_rotor", "s", r.s, 0.0, 2.523769597367);
        check(
            "gp_point_rotor",
            "e01",
            r.e01,
            0.6225843891066,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e02",
            r.e02,
            2.523769597367,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e03",
            r.e03,
            2.463407657554,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e04",
            r.e04,
            -1.472414264361,
            2.523769597367,
        );
        check("gp_point_rotor", "e12", r.e12, 0.0, 2.523769597367);
        check("gp_point_rotor", "e13", r.e13, 0.0, 2.523769597367);
        check("gp_point_rotor", "e14", r.e14, 0.0, 2.523769597367);
        check("gp_point_rotor", "e23", r.e23, 0.0, 2.523769597367);
        check("gp_point_rotor", "e24", r.e24, 0.0, 2.523769597367);
        check("gp_point_rotor", "e34", r.e34, 0.0, 2.523769597367);
        check(
            "gp_point_rotor",
            "e0123",
            r.e0123,
            -1.170090823378,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e0124",
            r.e0124,
            -0.5107202043857,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e0134",
            r.e0134,
            -0.6799714459125,
            2.523769597367,
        );
        check(
            "gp_point_rotor",
            "e0234",
            r.e0234,
            0.04164556667685,
            2.523769597367,
        );
        check("gp_point_rotor", "e1234", r.e1234, 0.0, 2.523769597367);
    }
}

#[test]
fn gp_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.32713077113103495,
            e01: -0.30457759499048437,
            e02: 0.7446702359264148,
            e03: 0.005336853241507167,
            e04: 0.11614444633467431,
        };
        let r = lib::gp_point_translator(a0, a1);
        check("gp_point_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_point_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_point_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_point_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_point_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.0795362145186316,
            e0124: 1.6988896828399034,
            e0134: 0.002618837193898548,
            e0234: 0.5382434793872366,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.8399331144352239,
            e01: -1.8788054574697302,
            e02: 0.6844604094609198,
            e03: -0.17465492248747005,
            e04: -0.08579661971660454,
        };
        let r = lib::gp_point_translator(a0, a1);
        check(
            "gp_point_translator",
            "e0123",
            r.e0123,
            0.9067382148062,
            1.42695370239,
        );
        check(
            "gp_point_translator",
            "e0124",
            r.e0124,
            -1.42695370239,
            1.42695370239,
        );
        check(
            "gp_point_translator",
            "e0134",
            r.e0134,
            -0.00219964808047,
            1.42695370239,
        );
        check(
            "gp_point_translator",
            "e0234",
            r.e0234,
            -0.4520885219662,
            1.42695370239,
        );
        check("gp_point_translator", "e1234", r.e1234, 0.0, 1.42695370239);
    }
}

#[test]
fn gp_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.3901315739964464,
            e01: -0.16986994934091354,
            e02: 0.3255251611019675,
            e03: 1.778712713407498,
            e04: 0.5474059907543766,
            e12: 1.3474955232114423,
            e13: -0.42124573652700087,
            e14: -0.6849777080044211,
            e23: -0.4212845473408892,
            e24: 0.1777440925785011,
            e34: 0.03983439511918162,
            e0123: -1.1134049801763835,
            e0124: 0.43414633320472945,
            e0134: 0.27069956145134855,
            e0234: 0.7061879042426545,
            e1234: -1.4610051662455261,
        };
        let r = lib::gp_point_motor(a0, a1);
        check("gp_point_motor", "s", r.s, 0.0, 1.0);
        check("gp_point_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_point_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_point_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_point_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_point_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_point_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_point_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_point_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_point_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_point_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_point_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_point_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_point_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_point_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_point_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.4800296861469613,
            e0124: -0.2069490639060305,
            e0134: 0.21115160277645584,
            e0234: -0.818018303516467,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.5181927651550873,
            e01: -0.7235727854359422,
            e02: -0.4169221011113215,
            e03: -0.9428734746290456,
            e04: 0.8892708633428172,
            e12: -0.23820078285517454,
            e13: 0.5512709783588099,
            e14: 1.4711905616229564,
            e23: 0.986653861144528,
            e24: -0.49012711896208205,
            e34: 1.9173210117115442,
            e0123: 0.026742523506842572,
            e0124: 1.9881823072570772,
            e0134: -1.248292517297795,
            e0234: 1.6635713518580775,
            e1234: 0.5056066015689353,
        };
        let r = lib::gp_point_motor(a0, a1);
        check("gp_point_motor", "s", r.s, 0.0, 2.011913149569);
        check(
            "gp_point_motor",
            "e01",
            r.e01,
            -1.393495350887,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e02",
            r.e02,
            1.421808962169,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e03",
            r.e03,
            0.7212858335716,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e04",
            r.e04,
            0.3986975597083,
            2.011913149569,
        );
        check("gp_point_motor", "e12", r.e12, 0.0, 2.011913149569);
        check("gp_point_motor", "e13", r.e13, 0.0, 2.011913149569);
        check("gp_point_motor", "e14", r.e14, 0.0, 2.011913149569);
        check("gp_point_motor", "e23", r.e23, 0.0, 2.011913149569);
        check("gp_point_motor", "e24", r.e24, 0.0, 2.011913149569);
        check("gp_point_motor", "e34", r.e34, 0.0, 2.011913149569);
        check(
            "gp_point_motor",
            "e0123",
            r.e0123,
            0.7679798726483,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e0124",
            r.e0124,
            0.5752762804114,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e0134",
            r.e0134,
            -0.4843329618492,
            2.011913149569,
        );
        check(
            "gp_point_motor",
            "e0234",
            r.e0234,
            2.011913149569,
            2.011913149569,
        );
        check("gp_point_motor", "e1234", r.e1234, 0.0, 2.011913149569);
    }
}

#[test]
fn gp_direction_hyperplane_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.761146432540228,
            e1: 1.404706276170076,
            e2: 0.4227608572632638,
            e3: 1.1049690843730864,
            e4: 0.5549274342723889,
        };
        let r = lib::gp_direction_hyperplane(a0, a1);
        check("gp_direction_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_direction_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_direction_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_direction_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_direction_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_direction_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_direction_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_direction_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_direction_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_direction_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.12416714181799333,
            e0124: 0.13733990817995084,
            e0134: 0.42830819978419993,
            e0234: 0.6134860711900915,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::gp_direction_hyperplane(a0, a1);
        check("gp_direction_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_direction_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_direction_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_direction_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_direction_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_direction_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_direction_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_direction_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_direction_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_direction_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_plane_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.8444621761603095,
            e02: 0.6989284579158949,
            e03: 0.6376124726526918,
            e04: -0.0789886830654538,
            e12: 0.1426036939381027,
            e13: 0.7481239227356038,
            e14: 1.1068747909315417,
            e23: -0.6627614321003672,
            e24: 1.5379876255835305,
            e34: 0.9483074895437986,
        };
        let r = lib::gp_direction_plane(a0, a1);
        check("gp_direction_plane", "s", r.s, 0.0, 1.0);
        check("gp_direction_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.4077498453498936,
            e0124: -1.901689850268594,
            e0134: 2.025286413384844,
            e0234: -2.5782932876931515,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::gp_direction_plane(a0, a1);
        check("gp_direction_plane", "s", r.s, 0.0, 1.0);
        check("gp_direction_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_line_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.9923940840510646,
            e013: -0.7999646600412825,
            e014: -0.7904550461270065,
            e023: 0.54282499368572,
            e024: 0.3747552227944239,
            e034: -2.1016109587902196,
            e123: 0.555273088356188,
            e124: -0.48051693538782647,
            e134: -1.9331254260051551,
            e234: -0.7074339637963256,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_line", "e4", r.e4, 0.0, 1.0);
        check("gp_direction_line", "e012", r.e012, 0.0, 1.0);
        check("gp_direction_line", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_line", "e014", r.e014, 0.0, 1.0);
        check("gp_direction_line", "e023", r.e023, 0.0, 1.0);
        check("gp_direction_line", "e024", r.e024, 0.0, 1.0);
        check("gp_direction_line", "e034", r.e034, 0.0, 1.0);
        check("gp_direction_line", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_line", "e124", r.e124, 0.0, 1.0);
        check("gp_direction_line", "e134", r.e134, 0.0, 1.0);
        check("gp_direction_line", "e234", r.e234, 0.0, 1.0);
        check("gp_direction_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.5793141738677782,
            e0124: -0.8507100176385621,
            e0134: 0.14460055779299383,
            e0234: -0.6128122680303174,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::gp_direction_line(a0, a1);
        check("gp_direction_line", "e0", r.e0, 0.0, 1.0);
        check("gp_direction_line", "e1", r.e1, 0.0, 1.0);
        check("gp_direction_line", "e2", r.e2, 0.0, 1.0);
        check("gp_direction_line", "e3", r.e3, 0.0, 1.0);
        check("gp_direction_line", "e4", r.e4, 0.0, 1.0);
        check("gp_direction_line", "e012", r.e012, 0.0, 1.0);
        check("gp_direction_line", "e013", r.e013, 0.0, 1.0);
        check("gp_direction_line", "e014", r.e014, 0.0, 1.0);
        check("gp_direction_line", "e023", r.e023, 0.0, 1.0);
        check("gp_direction_line", "e024", r.e024, 0.0, 1.0);
        check("gp_direction_line", "e034", r.e034, 0.0, 1.0);
        check("gp_direction_line", "e123", r.e123, 0.0, 1.0);
        check("gp_direction_line", "e124", r.e124, 0.0, 1.0);
        check("gp_direction_line", "e134", r.e134, 0.0, 1.0);
        check("gp_direction_line", "e234", r.e234, 0.0, 1.0);
        check("gp_direction_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_point_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.2202605075142211,
            e0124: 0.41467065852083496,
            e0134: 0.9238391191749289,
            e0234: 0.7908228967908453,
            e1234: -1.7015215494794091,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "s", r.s, 0.0, 1.0);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_point", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_point", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -1.0781615064002779,
            e0124: -0.18753185856076826,
            e0134: -0.19790237551410317,
            e0234: 1.2498086873978265,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_direction_point(a0, a1);
        check("gp_direction_point", "s", r.s, 0.0, 1.0);
        check("gp_direction_point", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_point", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_point", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_point", "e04", r.e04, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.9072521391959435,
            e12: -0.011065558494895702,
            e13: -1.0863694959342336,
            e14: 0.7656502778652579,
            e23: 1.600037631595269,
            e24: -1.0838638851396223,
            e34: -0.689274266115085,
            e1234: 0.39690344605989786,
        };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "s", r.s, 0.0, 1.0);
        check("gp_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 1.3915992507341641,
            e0124: -0.2589927608127258,
            e0134: -0.9235780606572359,
            e0234: 0.32735486519043266,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_direction_rotor(a0, a1);
        check("gp_direction_rotor", "s", r.s, 0.0, 1.0);
        check("gp_direction_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.33689769018927695,
            e01: -2.2648617177787886,
            e02: -0.20253905690262103,
            e03: -1.156623715695623,
            e04: -1.0530436862758918,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_translator", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 1.406782476395419,
            e0124: 0.41907384752832855,
            e0134: -0.3737522268704439,
            e0234: 1.1194405705746766,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::gp_direction_translator(a0, a1);
        check("gp_direction_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_translator", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn gp_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.7236026158638014,
            e01: -0.3622967180710862,
            e02: -1.2970711359757492,
            e03: 0.7282875312596572,
            e04: -0.3380649179680475,
            e12: 1.3896691135312975,
            e13: -0.9735266776277669,
            e14: 0.29181308309413373,
            e23: 0.5230146756058524,
            e24: -0.48847900692689317,
            e34: 0.16347033097329933,
            e0123: 0.8728020134246458,
            e0124: 0.3154381194996663,
            e0134: 0.9719569010487448,
            e0234: 0.8667311017598233,
            e1234: -0.12613310975516695,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "s", r.s, 0.0, 1.0);
        check("gp_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.33068419807763094,
            e0124: -2.2786490622652584,
            e0134: -0.6516095246864303,
            e0234: 1.176906655454595,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_direction_motor(a0, a1);
        check("gp_direction_motor", "s", r.s, 0.0, 1.0);
        check("gp_direction_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_direction_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_direction_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_direction_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_direction_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_direction_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_direction_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_direction_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_direction_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_direction_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_direction_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_direction_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_direction_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_direction_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_direction_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_hyperplane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -1.4541838749448601,
            e1: -0.8633712350675293,
            e2: -0.24002431878224542,
            e3: 0.586946606916835,
            e4: -0.7340419277879746,
        };
        let r = lib::gp_rotor_hyperplane(a0, a1);
        check("gp_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 1.1251660256125668,
            e12: -0.32535817928941835,
            e13: -0.6964396331571788,
            e14: 0.30707554620911437,
            e23: 0.07330651441756664,
            e24: 0.613738902751713,
            e34: 0.9672942809198584,
            e1234: 0.41843794826249503,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::gp_rotor_hyperplane(a0, a1);
        check("gp_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_rotor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.04248775933985727,
            e02: 1.0397638382633652,
            e03: -0.6792315753466283,
            e04: 1.5635070091340535,
            e12: 0.26298184986028217,
            e13: 1.7393936251977618,
            e14: -0.05186635122084494,
            e23: -1.7836614769323273,
            e24: 0.5765434695801948,
            e34: -0.47140046013567133,
        };
        let r = lib::gp_rotor_plane(a0, a1);
        check("gp_rotor_plane", "s", r.s, 0.0, 1.0);
        check("gp_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.5647169784307673,
            e12: 1.8521554847374417,
            e13: -0.19140976349732008,
            e14: -0.5918492257447576,
            e23: 0.8999584122985119,
            e24: 1.6481627896353448,
            e34: 0.8285360654483969,
            e1234: 0.5200862742614316,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::gp_rotor_plane(a0, a1);
        check("gp_rotor_plane", "s", r.s, 0.0, 1.0);
        check("gp_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.920260435968408,
            e013: 1.7326752913992531,
            e014: -0.45127781887939505,
            e023: -1.9107694717281591,
            e024: 1.4851545162224966,
            e034: -0.1213556997804601,
            e123: 0.9275000342253676,
            e124: 0.44489053262985406,
            e134: -0.3219649965582575,
            e234: 1.1330507658876638,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("gp_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("gp_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("gp_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("gp_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("gp_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("gp_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("gp_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("gp_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("gp_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1972271248522095,
            e12: 0.47391447077236587,
            e13: 1.055263537228982,
            e14: 0.025311724596118922,
            e23: -0.013919402842573406,
            e24: -0.5273016983079083,
            e34: -0.19300637400462364,
            e1234: 1.9158893686749483,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::gp_rotor_line(a0, a1);
        check("gp_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("gp_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("gp_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("gp_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("gp_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("gp_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("gp_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("gp_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("gp_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("gp_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("gp_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("gp_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("gp_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.6359375621039449,
            e0124: 0.4404116173533391,
            e0134: 0.872207649097512,
            e0234: -0.5157178680947039,
            e1234: -0.061780673998845875,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "s", r.s, 0.0, 1.0);
        check("gp_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_point", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_point", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_point", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_point", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_point", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_point", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_point", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_point", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_point", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.8822785520314871,
            e12: -0.7361065634977514,
            e13: -2.8235819889662293,
            e14: 2.0655581416536886,
            e23: -0.9332765568315,
            e24: 0.10779116265992311,
            e34: -1.0259340812739937,
            e1234: 0.987763163464647,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_rotor_point(a0, a1);
        check("gp_rotor_point", "s", r.s, 0.0, 1.0);
        check("gp_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_point", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_point", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_point", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_point", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_point", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_point", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_point", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_point", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_point", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.3664688734169004,
            e0124: -0.8905270758693539,
            e0134: -2.835662944109958,
            e0234: -0.6889719808653141,
        };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "s", r.s, 0.0, 1.0);
        check("gp_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.13164506634304052,
            e12: -1.3536957983958917,
            e13: -0.6076320993725646,
            e14: 0.5541713498885081,
            e23: 0.9593924442080483,
            e24: -0.3327329868266849,
            e34: -0.6026402335586507,
            e1234: 0.008201560871038576,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::gp_rotor_direction(a0, a1);
        check("gp_rotor_direction", "s", r.s, 0.0, 1.0);
        check("gp_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.12382116447281971,
            e12: 0.6143518406936268,
            e13: -1.1915489889869046,
            e14: -0.05687738361945262,
            e23: 0.4025800814901219,
            e24: 0.367485538670877,
            e34: -1.016305508577695,
            e1234: 1.5652216502270193,
        };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.4895238388392673,
            e12: 1.0827126570318226,
            e13: 0.3818276403698387,
            e14: -0.32760421419691527,
            e23: -0.46485346398507904,
            e24: 2.422692653558481,
            e34: 1.7617995901637185,
            e1234: -0.3309395740553604,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_rotor_rotor(a0, a1);
        check("gp_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.0187189512182377,
            e01: -1.1037012728633162,
            e02: 3.210726323838197,
            e03: 0.7258217568103448,
            e04: 0.4812448933707284,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_translator", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_translator", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_translator", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_translator", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_translator", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.04171831859315828,
            e12: -0.2240258531496456,
            e13: 0.5127075957264252,
            e14: 0.03176249871914957,
            e23: 0.9352373373835082,
            e24: -1.6855079252091567,
            e34: 0.9018683027196988,
            e1234: -2.442583647068003,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::gp_rotor_translator(a0, a1);
        check("gp_rotor_translator", "s", r.s, 0.0, 1.0);
        check("gp_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_translator", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_translator", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_translator", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_translator", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_translator", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.2234818982070624,
            e01: -0.3355231179448563,
            e02: -0.3919595524943436,
            e03: 0.8717482457119369,
            e04: -1.1952001795091742,
            e12: 1.2691923461538626,
            e13: -0.6448184913955904,
            e14: 1.3070297719961292,
            e23: -0.6391769410089518,
            e24: -0.20832241116374142,
            e34: -0.6369713958532899,
            e0123: 0.5051483520620531,
            e0124: -0.327702958775115,
            e0134: 0.7906143977788,
            e0234: 0.9095590587354865,
            e1234: 1.417476812298305,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 1.053664460892156,
            e12: 0.8315810053722522,
            e13: -1.0869316968343847,
            e14: -0.03013123403915896,
            e23: 0.06860140027120394,
            e24: -0.6247026880043828,
            e34: 1.1170340074712362,
            e1234: -1.423173033913466,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_rotor_motor(a0, a1);
        check("gp_rotor_motor", "s", r.s, 0.0, 1.0);
        check("gp_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_translator_hyperplane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.9044769330701813,
            e1: 1.5413637883936795,
            e2: -0.06796258775399992,
            e3: 1.1953008134497158,
            e4: 0.13218296635205679,
        };
        let r = lib::gp_translator_hyperplane(a0, a1);
        check("gp_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_translator_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_translator_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_translator_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_translator_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_translator_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_translator_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_translator_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_translator_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_translator_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.34523964510779354,
            e01: 1.8326504925874276,
            e02: -0.180515325480283,
            e03: 0.060782827163598036,
            e04: 0.5774432009900637,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::gp_translator_hyperplane(a0, a1);
        check("gp_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_translator_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_translator_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_translator_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_translator_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_translator_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_translator_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_translator_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_translator_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_translator_hyperplane", "e01234", r.e01234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.5130825532237319,
            e02: 1.602572314059985,
            e03: -0.13472989187528472,
            e04: -1.4468920160709071,
            e12: -0.06394136866675887,
            e13: -0.6050388061907831,
            e14: -0.24290903068064817,
            e23: 0.2829137597336778,
            e24: -1.7268092168436844,
            e34: 0.1354372432110442,
        };
        let r = lib::gp_translator_plane(a0, a1);
        check("gp_translator_plane", "s", r.s, 0.0, 1.0);
        check("gp_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.34038890533684973,
            e01: 0.25872617368390477,
            e02: -0.44520667238456635,
            e03: -1.0848317010614705,
            e04: 2.315345213667209,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::gp_translator_plane(a0, a1);
        check("gp_translator_plane", "s", r.s, 0.0, 1.0);
        check("gp_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_plane", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.5334144361611429,
            e013: -1.478011054244182,
            e014: 1.5676980117263553,
            e023: -1.956525329824883,
            e024: -0.7603199214889126,
            e034: -0.9948737844435949,
            e123: -0.4948912204369676,
            e124: -1.1762035610978665,
            e134: -0.8307703258230555,
            e234: -0.145750107224001,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_line", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_line", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_line", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_line", "e4", r.e4, 0.0, 1.0);
        check("gp_translator_line", "e012", r.e012, 0.0, 1.0);
        check("gp_translator_line", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_line", "e014", r.e014, 0.0, 1.0);
        check("gp_translator_line", "e023", r.e023, 0.0, 1.0);
        check("gp_translator_line", "e024", r.e024, 0.0, 1.0);
        check("gp_translator_line", "e034", r.e034, 0.0, 1.0);
        check("gp_translator_line", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_line", "e124", r.e124, 0.0, 1.0);
        check("gp_translator_line", "e134", r.e134, 0.0, 1.0);
        check("gp_translator_line", "e234", r.e234, 0.0, 1.0);
        check("gp_translator_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.0378451881512976,
            e01: 0.36007973805982235,
            e02: 0.05977293491823929,
            e03: 0.36362174823762716,
            e04: -0.7619409255185338,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::gp_translator_line(a0, a1);
        check("gp_translator_line", "e0", r.e0, 0.0, 1.0);
        check("gp_translator_line", "e1", r.e1, 0.0, 1.0);
        check("gp_translator_line", "e2", r.e2, 0.0, 1.0);
        check("gp_translator_line", "e3", r.e3, 0.0, 1.0);
        check("gp_translator_line", "e4", r.e4, 0.0, 1.0);
        check("gp_translator_line", "e012", r.e012, 0.0, 1.0);
        check("gp_translator_line", "e013", r.e013, 0.0, 1.0);
        check("gp_translator_line", "e014", r.e014, 0.0, 1.0);
        check("gp_translator_line", "e023", r.e023, 0.0, 1.0);
        check("gp_translator_line", "e024", r.e024, 0.0, 1.0);
        check("gp_translator_line", "e034", r.e034, 0.0, 1.0);
        check("gp_translator_line", "e123", r.e123, 0.0, 1.0);
        check("gp_translator_line", "e124", r.e124, 0.0, 1.0);
        check("gp_translator_line", "e134", r.e134, 0.0, 1.0);
        check("gp_translator_line", "e234", r.e234, 0.0, 1.0);
        check("gp_translator_line", "e01234", r.e01234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.977125354539463,
            e0124: 0.2869762620458229,
            e0134: -1.1804161892106815,
            e0234: 1.4157759443945446,
            e1234: 2.1346606191168433,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.6353804175490939,
            e01: -1.717767190808569,
            e02: 0.6330865847985871,
            e03: -1.1549699294878488,
            e04: 0.68339667646353,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_translator_point(a0, a1);
        check("gp_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_point", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.3991684055620346,
            e0124: 0.9237399306469051,
            e0134: -1.4360299983340872,
            e0234: 1.3979637490572066,
        };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.183846593199964,
            e01: 0.19798564603184954,
            e02: 1.7544953386965003,
            e03: 0.7137747065512831,
            e04: 1.7293175133771859,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::gp_translator_direction(a0, a1);
        check("gp_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_direction", "e0234", r.e0234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.14833905419428248,
            e12: 0.7903098157334991,
            e13: -0.6237069664474194,
            e14: -0.03844118607758335,
            e23: -0.774339412552815,
            e24: -2.087284649086115,
            e34: 0.5284606091887885,
            e1234: -0.22577384217993537,
        };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.5115234069863686,
            e01: 1.691849640824414,
            e02: 0.6937028265105131,
            e03: -0.32758640949342205,
            e04: 2.029447367094643,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_translator_rotor(a0, a1);
        check("gp_translator_rotor", "s", r.s, 0.0, 1.0);
        check("gp_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.8021471730036913,
            e01: -1.0108002693546008,
            e02: 0.6696689475949218,
            e03: 0.14948244143851058,
            e04: -0.28979396222176695,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_translator", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.3418835064382548,
            e01: 0.8733774599516081,
            e02: -0.32618548754170634,
            e03: 2.1694677741048105,
            e04: 0.2786062907444326,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::gp_translator_translator(a0, a1);
        check("gp_translator_translator", "s", r.s, 0.0, 1.0);
        check("gp_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_translator", "e04", r.e04, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.0415145101009238,
            e01: -0.8434613427501829,
            e02: -0.0332430874033484,
            e03: 0.027525457740122106,
            e04: 1.3791008978783712,
            e12: 0.6358348963879569,
            e13: 1.0541714222182577,
            e14: -0.808883454779673,
            e23: -0.8196857627670864,
            e24: 0.0608473261133485,
            e34: -0.1815503898431079,
            e0123: 1.360267151514513,
            e0124: -1.4184312536244488,
            e0134: -1.3470500575907707,
            e0234: -1.2043447933067342,
            e1234: -0.9049699396345907,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3983146621626861,
            e01: 0.21768880951247668,
            e02: 0.21082391589488544,
            e03: 1.016056869732132,
            e04: -0.09227967293576635,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_translator_motor(a0, a1);
        check("gp_translator_motor", "s", r.s, 0.0, 1.0);
        check("gp_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_hyperplane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.4349546333901832,
            e1: -0.060643394344562805,
            e2: 0.019036045494385007,
            e3: 1.885461979584751,
            e4: 0.15435324370045386,
        };
        let r = lib::gp_motor_hyperplane(a0, a1);
        check("gp_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_motor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_motor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_motor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_motor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_motor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_motor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_motor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_motor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_motor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.16699448668078343,
            e01: -0.9429440628488007,
            e02: 0.44348601421649,
            e03: 0.030912334813005513,
            e04: 1.213269347607206,
            e12: 0.6576147316778558,
            e13: 1.2386805197556239,
            e14: 0.4567714570388859,
            e23: 0.4483898124433466,
            e24: -0.22454443557293877,
            e34: 0.3084949006189981,
            e0123: 0.3517271416070206,
            e0124: -0.5069053454790388,
            e0134: -0.11863960526029801,
            e0234: 0.6775355112215823,
            e1234: 0.5032982521981163,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::gp_motor_hyperplane(a0, a1);
        check("gp_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("gp_motor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("gp_motor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("gp_motor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("gp_motor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("gp_motor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("gp_motor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("gp_motor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("gp_motor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("gp_motor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.14145418236136875,
            e02: 0.2745302167862238,
            e03: -1.1789730146804753,
            e04: -2.787147789635681,
            e12: -1.6034561473385995,
            e13: 0.9161485783224027,
            e14: 0.00875359432197843,
            e23: 1.1636271712468793,
            e24: 0.241050793756371,
            e34: 1.3936801320088175,
        };
        let r = lib::gp_motor_plane(a0, a1);
        check("gp_motor_plane", "s", r.s, 0.0, 1.0);
        check("gp_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.36282530519649014,
            e01: 0.024778229322643737,
            e02: -1.2543828280395002,
            e03: 0.9164190270691116,
            e04: 0.2945370405154626,
            e12: -0.2856222677304204,
            e13: -0.9830323148174823,
            e14: 2.6365121134783003,
            e23: -0.69653204863452,
            e24: -0.5844420262808809,
            e34: -0.05208617521582547,
            e0123: 0.4627781981807361,
            e0124: -0.2707357531838287,
            e0134: -0.8902065531568886,
            e0234: -1.3651624310178676,
            e1234: -1.226163229943519,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::gp_motor_plane(a0, a1);
        check("gp_motor_plane", "s", r.s, 0.0, 1.0);
        check("gp_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.03854633033854033,
            e013: -1.4112120696410373,
            e014: 0.42834067575388446,
            e023: -0.7179660782528523,
            e024: -2.278160577154442,
            e034: -0.055113225211501464,
            e123: 1.5256548196586506,
            e124: -0.051646089274573745,
            e134: -0.622727511145309,
            e234: -0.6332200364739482,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_line", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_line", "e4", r.e4, 0.0, 1.0);
        check("gp_motor_line", "e012", r.e012, 0.0, 1.0);
        check("gp_motor_line", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_line", "e014", r.e014, 0.0, 1.0);
        check("gp_motor_line", "e023", r.e023, 0.0, 1.0);
        check("gp_motor_line", "e024", r.e024, 0.0, 1.0);
        check("gp_motor_line", "e034", r.e034, 0.0, 1.0);
        check("gp_motor_line", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_line", "e124", r.e124, 0.0, 1.0);
        check("gp_motor_line", "e134", r.e134, 0.0, 1.0);
        check("gp_motor_line", "e234", r.e234, 0.0, 1.0);
        check("gp_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6978553224923449,
            e01: 0.1946274885174101,
            e02: -0.8963555413813049,
            e03: -0.9807743926948755,
            e04: 0.40784137826233097,
            e12: -1.024324176928646,
            e13: 1.2160493464863888,
            e14: 0.5411997964754112,
            e23: -0.734026231811901,
            e24: 1.2384065765395003,
            e34: -1.5275352705495588,
            e0123: -0.9692754263624014,
            e0124: 0.08238584767548297,
            e0134: 1.4439437574805243,
            e0234: -0.17727647084891177,
            e1234: 1.1616537685660404,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::gp_motor_line(a0, a1);
        check("gp_motor_line", "e0", r.e0, 0.0, 1.0);
        check("gp_motor_line", "e1", r.e1, 0.0, 1.0);
        check("gp_motor_line", "e2", r.e2, 0.0, 1.0);
        check("gp_motor_line", "e3", r.e3, 0.0, 1.0);
        check("gp_motor_line", "e4", r.e4, 0.0, 1.0);
        check("gp_motor_line", "e012", r.e012, 0.0, 1.0);
        check("gp_motor_line", "e013", r.e013, 0.0, 1.0);
        check("gp_motor_line", "e014", r.e014, 0.0, 1.0);
        check("gp_motor_line", "e023", r.e023, 0.0, 1.0);
        check("gp_motor_line", "e024", r.e024, 0.0, 1.0);
        check("gp_motor_line", "e034", r.e034, 0.0, 1.0);
        check("gp_motor_line", "e123", r.e123, 0.0, 1.0);
        check("gp_motor_line", "e124", r.e124, 0.0, 1.0);
        check("gp_motor_line", "e134", r.e134, 0.0, 1.0);
        check("gp_motor_line", "e234", r.e234, 0.0, 1.0);
        check("gp_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.984240163324379,
            e0124: -0.2062694916137191,
            e0134: 0.9370749205606779,
            e0234: -2.091069477816999,
            e1234: -1.8812449576970387,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "s", r.s, 0.0, 1.0);
        check("gp_motor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_point", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_point", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_point", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_point", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_point", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_point", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_point", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_point", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_point", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.2098908595156743,
            e01: -0.5500213523635825,
            e02: -0.5044508614165576,
            e03: -0.0362436782651349,
            e04: -1.4041768086001416,
            e12: 0.4536733256890533,
            e13: -1.788851981429504,
            e14: -1.0333390850704371,
            e23: -0.6659150239091985,
            e24: -0.23541570924832134,
            e34: -0.6805797982993872,
            e0123: -0.22088798297172008,
            e0124: 0.38699782273151784,
            e0134: -0.4518330676074253,
            e0234: -0.5162368372948081,
            e1234: 0.9174530935132383,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_motor_point(a0, a1);
        check("gp_motor_point", "s", r.s, 0.0, 1.0);
        check("gp_motor_point", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_point", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_point", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_point", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_point", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_point", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_point", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_point", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_point", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_point", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.060691523108584486,
            e0124: 0.05114934565850504,
            e0134: -1.104521677012616,
            e0234: 0.4765662806694816,
        };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "s", r.s, 0.0, 1.0);
        check("gp_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.12682376336986198,
            e01: 0.8815805568240006,
            e02: -0.04183349018883712,
            e03: -0.5558050584577089,
            e04: 0.5389610232864117,
            e12: 0.4186467537396977,
            e13: 0.5999690004180049,
            e14: 0.6766176194534613,
            e23: 1.5832346654731881,
            e24: 0.04423485777669827,
            e34: -1.6207500576500828,
            e0123: 1.0990685164954164,
            e0124: -0.8252827302784073,
            e0134: 0.673466333512645,
            e0234: 0.11321727943445027,
            e1234: 0.8638491249649095,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::gp_motor_direction(a0, a1);
        check("gp_motor_direction", "s", r.s, 0.0, 1.0);
        check("gp_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_direction", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_direction", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_direction", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_direction", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_direction", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_direction", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_direction", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_direction", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_direction", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.13754828959474666,
            e12: 0.9513951866926249,
            e13: -1.1009076890745493,
            e14: 1.6459987711517958,
            e23: -1.1973325058084707,
            e24: -1.010583836119371,
            e34: -0.5163754442610158,
            e1234: 1.050248450152419,
        };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.00303419235292561,
            e01: 0.03446923832555428,
            e02: 1.4864044379930674,
            e03: -1.2671959630885363,
            e04: 1.3433775736878486,
            e12: 0.09836534940718868,
            e13: 0.30911504729408656,
            e14: -0.2937136856113812,
            e23: -1.4782905140644,
            e24: -0.23720505127294167,
            e34: 1.2377200811953815,
            e0123: -0.7279935882810017,
            e0124: 0.5422813744572427,
            e0134: -1.6089731835038275,
            e0234: -1.0484589803498694,
            e1234: 0.6733023265824846,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_motor_rotor(a0, a1);
        check("gp_motor_rotor", "s", r.s, 0.0, 1.0);
        check("gp_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_rotor", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.0002357405703332981,
            e01: 0.48483541728400276,
            e02: -0.8851792628155809,
            e03: 0.9054452912613769,
            e04: 0.09717383723192373,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_translator", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_translator", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_translator", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_translator", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_translator", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.6674809806087436,
            e01: -0.08125282892358746,
            e02: 1.6709912565159806,
            e03: -0.5109060498912029,
            e04: 1.0037001521590379,
            e12: -0.10594470318701578,
            e13: 0.14524804376561248,
            e14: 1.6709628196403847,
            e23: -1.0851743921777977,
            e24: -1.1130553377527903,
            e34: -0.44173363748490785,
            e0123: 0.41857640359430565,
            e0124: -0.4619076196817105,
            e0134: 0.13289174723390357,
            e0234: -0.07285542499952519,
            e1234: -1.0393956216967144,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::gp_motor_translator(a0, a1);
        check("gp_motor_translator", "s", r.s, 0.0, 1.0);
        check("gp_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_translator", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_translator", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_translator", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_translator", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_translator", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn gp_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.1551117121701141,
            e01: 0.18842485356021482,
            e02: 1.4418749965981683,
            e03: -0.040265784573132575,
            e04: 0.6427761152046623,
            e12: -0.16856733385734657,
            e13: -1.797422901287511,
            e14: -1.3149433354925226,
            e23: 1.1784578051485084,
            e24: 1.935332935012384,
            e34: 0.3299583818866615,
            e0123: -0.7926968743701416,
            e0124: 1.4231520988391158,
            e0134: -0.4404754085095526,
            e0234: 0.10849616052576747,
            e1234: 0.8319680622977677,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.0319731497029578,
            e01: -1.8980610120899108,
            e02: 0.6683716222079061,
            e03: 1.4734652692363153,
            e04: 0.3006691865178324,
            e12: 0.012904339105756809,
            e13: -0.3783289565857901,
            e14: 1.969872130044398,
            e23: 1.7478140438560503,
            e24: 0.2005560435706275,
            e34: 0.26236332444885263,
            e0123: -2.1592759277108646,
            e0124: 0.825644665292641,
            e0134: 1.644009795320078,
            e0234: -0.24357460640392742,
            e1234: 0.4312661320274837,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::gp_motor_motor(a0, a1);
        check("gp_motor_motor", "s", r.s, 0.0, 1.0);
        check("gp_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("gp_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("gp_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("gp_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("gp_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("gp_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("gp_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("gp_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("gp_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("gp_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("gp_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("gp_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("gp_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("gp_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("gp_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_hyperplane_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 2.041264528934937,
            e1: -0.41316872319783055,
            e2: 0.7070426315209892,
            e3: -1.7861642531590383,
            e4: -1.383796794497726,
        };
        let r = lib::wedge_hyperplane_hyperplane(a0, a1);
        check("wedge_hyperplane_hyperplane", "e01", r.e01, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e02", r.e02, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e03", r.e03, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e04", r.e04, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e12", r.e12, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e13", r.e13, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e14", r.e14, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e23", r.e23, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e24", r.e24, 0.0, 1.0);
        check("wedge_hyperplane_hyperplane", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.8925643529226196,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -1.4724654677669629,
            e1: 0.2765633147706801,
            e2: -0.09146162641725879,
            e3: 0.713916117997315,
            e4: -1.2380382970220105,
        };
        let r = lib::wedge_hyperplane_hyperplane(a0, a1);
        check(
            "wedge_hyperplane_hyperplane",
            "e01",
            r.e01,
            0.2468505560904,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e02",
            r.e02,
            -0.08163538740037,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e03",
            r.e03,
            0.6372160779013,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e04",
            r.e04,
            -1.105028851475,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e12",
            r.e12,
            0.0,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e13",
            r.e13,
            0.0,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e14",
            r.e14,
            0.0,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e23",
            r.e23,
            0.0,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e24",
            r.e24,
            0.0,
            1.105028851475,
        );
        check(
            "wedge_hyperplane_hyperplane",
            "e34",
            r.e34,
            0.0,
            1.105028851475,
        );
    }
}

#[test]
fn wedge_hyperplane_plane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.6263789803025659,
            e02: -0.31171571445026275,
            e03: 0.36394992588170216,
            e04: 0.08799951760061238,
            e12: -0.35735097076294947,
            e13: -1.070334551090655,
            e14: -0.8107700968633975,
            e23: -1.6032055647847205,
            e24: -0.5088063955750353,
            e34: -0.9879167370869767,
        };
        let r = lib::wedge_hyperplane_plane(a0, a1);
        check("wedge_hyperplane_plane", "e012", r.e012, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e013", r.e013, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e014", r.e014, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e023", r.e023, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e024", r.e024, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e034", r.e034, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e123", r.e123, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e124", r.e124, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e134", r.e134, 0.0, 1.0);
        check("wedge_hyperplane_plane", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 1.6519422721071917,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.983080858128572,
            e02: 0.9901269246740237,
            e03: 0.47021359382742745,
            e04: -1.1847526431590711,
            e12: -0.05548418351522161,
            e13: 0.024793915655763398,
            e14: -2.2715289714477005,
            e23: 0.7743404424977959,
            e24: 0.12499702445346772,
            e34: -0.5554188140045805,
        };
        let r = lib::wedge_hyperplane_plane(a0, a1);
        check(
            "wedge_hyperplane_plane",
            "e012",
            r.e012,
            -0.09165666818215,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e013",
            r.e013,
            0.04095811736282,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e014",
            r.e014,
            -3.752434730251,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e023",
            r.e023,
            1.279165709964,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e024",
            r.e024,
            0.2064878685823,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e034",
            r.e034,
            -0.9175198175778,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e123",
            r.e123,
            0.0,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e124",
            r.e124,
            0.0,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e134",
            r.e134,
            0.0,
            3.752434730251,
        );
        check(
            "wedge_hyperplane_plane",
            "e234",
            r.e234,
            0.0,
            3.752434730251,
        );
    }
}

#[test]
fn wedge_hyperplane_line_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.0377893269407545,
            e013: 0.4810694117120665,
            e014: 1.5655637031088558,
            e023: -0.26087829757959086,
            e024: -0.9994973362983517,
            e034: -0.1538226111254607,
            e123: -0.7116895348939726,
            e124: 0.37253631979608043,
            e134: 0.3037692191842316,
            e234: -0.939757165863741,
        };
        let r = lib::wedge_hyperplane_line(a0, a1);
        check("wedge_hyperplane_line", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_hyperplane_line", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_hyperplane_line", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_hyperplane_line", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_hyperplane_line", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.5064976273734603,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.22664377085321863,
            e013: -0.7460507507623542,
            e014: 0.45447238256992173,
            e023: -0.6266950547491508,
            e024: 0.20398726730796246,
            e034: 0.6168766304856558,
            e123: -0.09697893259915626,
            e124: 1.2635467448034696,
            e134: -1.0263285097211183,
            e234: 0.15692649758690677,
        };
        let r = lib::wedge_hyperplane_line(a0, a1);
        check(
            "wedge_hyperplane_line",
            "e0123",
            r.e0123,
            -0.04911959926668,
            1.0,
        );
        check(
            "wedge_hyperplane_line",
            "e0124",
            r.e0124,
            0.6399834283184,
            1.0,
        );
        check(
            "wedge_hyperplane_line",
            "e0134",
            r.e0134,
            -0.5198329550795,
            1.0,
        );
        check(
            "wedge_hyperplane_line",
            "e0234",
            r.e0234,
            0.0794828986998,
            1.0,
        );
        check("wedge_hyperplane_line", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_hyperplane_point_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.09889476399314447,
            e0124: -0.6788156902010688,
            e0134: 2.288647456770365,
            e0234: 0.7742306931633045,
            e1234: 1.4108176520450815,
        };
        let r = lib::wedge_hyperplane_point(a0, a1);
        check("wedge_hyperplane_point", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.15742709148044218,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.9764013198149581,
            e0124: -2.605095201652752,
            e0134: -0.6349856766686465,
            e0234: 0.7041367248216025,
            e1234: 0.2772543859513951,
        };
        let r = lib::wedge_hyperplane_point(a0, a1);
        check(
            "wedge_hyperplane_point",
            "e01234",
            r.e01234,
            -0.04364735158052,
            1.0,
        );
    }
}

#[test]
fn wedge_hyperplane_direction_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 2.0622380088108234,
            e0124: 0.5195174225043977,
            e0134: 0.2013414404719328,
            e0234: -0.3066680420334733,
        };
        let r = lib::wedge_hyperplane_direction(a0, a1);
        check("wedge_hyperplane_direction", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.11486102636741587,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.9863998361742142,
            e0124: 0.08036394697795732,
            e0134: 1.542487044123966,
            e0234: 0.7543109175706896,
        };
        let r = lib::wedge_hyperplane_direction(a0, a1);
        check("wedge_hyperplane_direction", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_hyperplane_rotor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.012039840911874107,
            e12: -0.1984990261012299,
            e13: -1.0661361189771852,
            e14: -0.2651679900405819,
            e23: 0.9676652531826092,
            e24: -1.0765023298880667,
            e34: -1.807764047186816,
            e1234: -0.05342432890860986,
        };
        let r = lib::wedge_hyperplane_rotor(a0, a1);
        check("wedge_hyperplane_rotor", "e0", r.e0, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e012", r.e012, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e014", r.e014, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e023", r.e023, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e024", r.e024, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e034", r.e034, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.0758951573747265,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.08770976706230789,
            e12: 0.23473530285467503,
            e13: 1.9024967301898514,
            e14: -1.0872845612648434,
            e23: 0.1315817819943407,
            e24: -1.1290523791669214,
            e34: 0.6830109411692432,
            e1234: -0.7033177233878539,
        };
        let r = lib::wedge_hyperplane_rotor(a0, a1);
        check(
            "wedge_hyperplane_rotor",
            "e0",
            r.e0,
            -0.006656746574494,
            1.0,
        );
        check("wedge_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check(
            "wedge_hyperplane_rotor",
            "e012",
            r.e012,
            -0.01781527275156,
            1.0,
        );
        check(
            "wedge_hyperplane_rotor",
            "e013",
            r.e013,
            -0.1443902887427,
            1.0,
        );
        check(
            "wedge_hyperplane_rotor",
            "e014",
            r.e014,
            0.08251963288831,
            1.0,
        );
        check(
            "wedge_hyperplane_rotor",
            "e023",
            r.e023,
            -0.009986420052107,
            1.0,
        );
        check(
            "wedge_hyperplane_rotor",
            "e024",
            r.e024,
            0.08568960800118,
            1.0,
        );
        check(
            "wedge_hyperplane_rotor",
            "e034",
            r.e034,
            -0.0518372228687,
            1.0,
        );
        check("wedge_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("wedge_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check(
            "wedge_hyperplane_rotor",
            "e01234",
            r.e01234,
            0.05337840930096,
            1.0,
        );
    }
}

#[test]
fn wedge_hyperplane_translator_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.6755069089308134,
            e01: -1.2646764460497986,
            e02: -0.3776322411975546,
            e03: 1.7619893655724115,
            e04: 1.4367552630172715,
        };
        let r = lib::wedge_hyperplane_translator(a0, a1);
        check("wedge_hyperplane_translator", "e0", r.e0, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e3", r.e3, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e4", r.e4, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e012", r.e012, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e014", r.e014, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e023", r.e023, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e024", r.e024, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e034", r.e034, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e123", r.e123, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e124", r.e124, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e134", r.e134, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e234", r.e234, 0.0, 1.0);
        check("wedge_hyperplane_translator", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 2.027542337358126,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.6907519452881405,
            e01: -0.9807717468367413,
            e02: -0.38581920017039445,
            e03: -0.7645187295489141,
            e04: 1.0644947536456275,
        };
        let r = lib::wedge_hyperplane_translator(a0, a1);
        check(
            "wedge_hyperplane_translator",
            "e0",
            r.e0,
            -1.400528813684,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e1",
            r.e1,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e2",
            r.e2,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e3",
            r.e3,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e4",
            r.e4,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e012",
            r.e012,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e013",
            r.e013,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e014",
            r.e014,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e023",
            r.e023,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e024",
            r.e024,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e034",
            r.e034,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e123",
            r.e123,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e124",
            r.e124,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e134",
            r.e134,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e234",
            r.e234,
            0.0,
            1.400528813684,
        );
        check(
            "wedge_hyperplane_translator",
            "e01234",
            r.e01234,
            0.0,
            1.400528813684,
        );
    }
}

#[test]
fn wedge_hyperplane_motor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.8062954199895569,
            e01: -0.4461833031329368,
            e02: -0.19467420150303283,
            e03: -0.14645460956574746,
            e04: -2.029687793502271,
            e12: 1.5583254455479962,
            e13: -0.19725424465586294,
            e14: 0.37808843051134927,
            e23: -0.21277063151820194,
            e24: -0.052276274199778684,
            e34: 0.4521358717781501,
            e0123: -0.4054836838595198,
            e0124: 0.8689139058617741,
            e0134: 0.3448890270388716,
            e0234: -1.5728150327388313,
            e1234: -0.28614948306287696,
        };
        let r = lib::wedge_hyperplane_motor(a0, a1);
        check("wedge_hyperplane_motor", "e0", r.e0, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e1", r.e1, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e2", r.e2, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e3", r.e3, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e4", r.e4, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e012", r.e012, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e014", r.e014, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e023", r.e023, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e024", r.e024, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e034", r.e034, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e123", r.e123, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e124", r.e124, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e134", r.e134, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e234", r.e234, 0.0, 1.0);
        check("wedge_hyperplane_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -1.9807692256502458,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.12556315498392193,
            e01: 2.686481227855198,
            e02: 0.6401152575644076,
            e03: 1.7229005957248502,
            e04: 1.4730445809612325,
            e12: -0.3794578811808555,
            e13: 0.3132397215129102,
            e14: 0.8529353660869565,
            e23: 1.0373157282261287,
            e24: 0.31870859778973953,
            e34: 0.5802567982307157,
            e0123: -1.145252042124944,
            e0124: -1.3650748015301568,
            e0134: 0.04767943112037832,
            e0234: -0.551121280394229,
            e1234: -0.5788603103886096,
        };
        let r = lib::wedge_hyperplane_motor(a0, a1);
        check(
            "wedge_hyperplane_motor",
            "e0",
            r.e0,
            -0.2487116332677,
            2.054683071753,
        );
        check("wedge_hyperplane_motor", "e1", r.e1, 0.0, 2.054683071753);
        check("wedge_hyperplane_motor", "e2", r.e2, 0.0, 2.054683071753);
        check("wedge_hyperplane_motor", "e3", r.e3, 0.0, 2.054683071753);
        check("wedge_hyperplane_motor", "e4", r.e4, 0.0, 2.054683071753);
        check(
            "wedge_hyperplane_motor",
            "e012",
            r.e012,
            0.7516184934735,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e013",
            r.e013,
            -0.620455600624,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e014",
            r.e014,
            -1.689468124614,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e023",
            r.e023,
            -2.054683071753,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e024",
            r.e024,
            -0.6312881824521,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e034",
            r.e034,
            -1.14935480891,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e123",
            r.e123,
            0.0,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e124",
            r.e124,
            0.0,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e134",
            r.e134,
            0.0,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e234",
            r.e234,
            0.0,
            2.054683071753,
        );
        check(
            "wedge_hyperplane_motor",
            "e01234",
            r.e01234,
            1.146588688768,
            2.054683071753,
        );
    }
}

#[test]
fn wedge_plane_hyperplane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.38211851443120703,
            e1: 0.7173571658378832,
            e2: 0.9595040067655739,
            e3: 0.5345804050694674,
            e4: -0.7848653282544444,
        };
        let r = lib::wedge_plane_hyperplane(a0, a1);
        check("wedge_plane_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_plane_hyperplane", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.6494149894768243,
            e02: -1.1975122174238095,
            e03: 0.6541519559797034,
            e04: -0.016406825892837835,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.12931305253048528,
            e1: 2.113374312199451,
            e2: -1.8201505269567604,
            e3: -0.29807007234231053,
            e4: -0.6107695648212738,
        };
        let r = lib::wedge_plane_hyperplane(a0, a1);
        check(
            "wedge_plane_hyperplane",
            "e012",
            r.e012,
            1.348758523539,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e013",
            r.e013,
            -1.576039112936,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e014",
            r.e014,
            -0.3619691461245,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e023",
            r.e023,
            1.547597580665,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e024",
            r.e024,
            0.7015411231096,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e034",
            r.e034,
            -0.4044264892615,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e123",
            r.e123,
            0.0,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e124",
            r.e124,
            0.0,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e134",
            r.e134,
            0.0,
            1.576039112936,
        );
        check(
            "wedge_plane_hyperplane",
            "e234",
            r.e234,
            0.0,
            1.576039112936,
        );
    }
}

#[test]
fn wedge_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.06659092564561706,
            e02: -1.9365213654785345,
            e03: -1.265242262476373,
            e04: 0.12029349731245466,
            e12: -1.160040724810889,
            e13: 0.6219482337935258,
            e14: -0.21381709625528914,
            e23: 0.770332748071598,
            e24: -1.646469953818448,
            e34: 1.4221627162329096,
        };
        let r = lib::wedge_plane_plane(a0, a1);
        check("wedge_plane_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_plane_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_plane_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_plane_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_plane_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.18630067308717213,
            e02: 2.0920463121667066,
            e03: -0.5531610706054724,
            e04: 0.7061364965272348,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.975821979055767,
            e02: 0.008605482934336963,
            e03: -1.218205952991152,
            e04: -0.22228274074940013,
            e12: 0.14534629601817153,
            e13: 0.5026269737879905,
            e14: -0.5284062620316015,
            e23: -0.05565427699893709,
            e24: -0.8162392400654142,
            e34: 0.7382381863933981,
        };
        let r = lib::wedge_plane_plane(a0, a1);
        check(
            "wedge_plane_plane",
            "e0123",
            r.e0123,
            -1.142287248888,
            1.142287248888,
        );
        check(
            "wedge_plane_plane",
            "e0124",
            r.e0124,
            1.056018776238,
            1.142287248888,
        );
        check(
            "wedge_plane_plane",
            "e0134",
            r.e0134,
            0.2001637477344,
            1.142287248888,
        );
        check(
            "wedge_plane_plane",
            "e0234",
            r.e0234,
            1.053617187263,
            1.142287248888,
        );
        check("wedge_plane_plane", "e1234", r.e1234, 0.0, 1.142287248888);
    }
}

#[test]
fn wedge_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.02808955780473,
            e013: -0.20763874390696974,
            e014: -0.3229171525661833,
            e023: -0.01942599016174631,
            e024: -0.06266184231843065,
            e034: -0.4168685538119829,
            e123: -0.15395864948979923,
            e124: 0.22451528880360702,
            e134: 1.5752660320926426,
            e234: 0.2241916488761165,
        };
        let r = lib::wedge_plane_line(a0, a1);
        check("wedge_plane_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.3847332629807265,
            e02: 1.3816122833968516,
            e03: -0.48104439989858977,
            e04: -0.2968491846160169,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.8093477943693387,
            e013: -0.41043796620983336,
            e014: 0.07911746008861471,
            e023: -1.92326281361488,
            e024: -0.5682288220444205,
            e034: 0.38173393015421286,
            e123: 2.2161343806722154,
            e124: 0.24179617500248043,
            e134: -0.2650883947491804,
            e234: -0.4563770097282593,
        };
        let r = lib::wedge_plane_line(a0, a1);
        check("wedge_plane_line", "e01234", r.e01234, 0.7322089542695, 1.0);
    }
}

#[test]
fn wedge_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.05197766826546984,
            e12: 1.8643085365175984,
            e13: -1.3014579432307831,
            e14: -0.00938116603696015,
            e23: 0.6735990022693726,
            e24: -0.8477559151723959,
            e34: 0.9080976791575301,
            e1234: -0.6758785600750887,
        };
        let r = lib::wedge_plane_rotor(a0, a1);
        check("wedge_plane_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_plane_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_plane_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_plane_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_plane_rotor", "e04", r.e04, 0.0, 1.0);
        check("wedge_plane_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_plane_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_plane_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_plane_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_plane_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_plane_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_plane_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_plane_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_plane_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.1511786268148456,
            e02: -0.06624683010854769,
            e03: 1.0842345335447432,
            e04: 1.4173826031493248,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.9830298755637252,
            e12: -0.8503061522940866,
            e13: -0.1448427535252356,
            e14: -1.7634875133244328,
            e23: 1.0789493810254907,
            e24: -1.307144625755645,
            e34: -1.3018196753382134,
            e1234: -0.05673102440258837,
        };
        let r = lib::wedge_plane_rotor(a0, a1);
        check("wedge_plane_rotor", "s", r.s, 0.0, 3.03277685279);
        check(
            "wedge_plane_rotor",
            "e01",
            r.e01,
            0.1486131067057,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e02",
            r.e02,
            -0.0651226131581,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e03",
            r.e03,
            1.065834938592,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e04",
            r.e04,
            1.393329444,
            3.03277685279,
        );
        check("wedge_plane_rotor", "e12", r.e12, 0.0, 3.03277685279);
        check("wedge_plane_rotor", "e13", r.e13, 0.0, 3.03277685279);
        check("wedge_plane_rotor", "e14", r.e14, 0.0, 3.03277685279);
        check("wedge_plane_rotor", "e23", r.e23, 0.0, 3.03277685279);
        check("wedge_plane_rotor", "e24", r.e24, 0.0, 3.03277685279);
        check("wedge_plane_rotor", "e34", r.e34, 0.0, 3.03277685279);
        check(
            "wedge_plane_rotor",
            "e0123",
            r.e0123,
            -0.7684125818619,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e0124",
            r.e0124,
            -1.519646934876,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e0134",
            r.e0134,
            1.509929151504,
            3.03277685279,
        );
        check(
            "wedge_plane_rotor",
            "e0234",
            r.e0234,
            3.03277685279,
            3.03277685279,
        );
        check("wedge_plane_rotor", "e1234", r.e1234, 0.0, 3.03277685279);
    }
}

#[test]
fn wedge_plane_translator_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.07605783907548011,
            e01: 0.6102111219758138,
            e02: -0.7281605220369405,
            e03: -1.2872249293785196,
            e04: -0.6166215005696197,
        };
        let r = lib::wedge_plane_translator(a0, a1);
        check("wedge_plane_translator", "s", r.s, 0.0, 1.0);
        check("wedge_plane_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_plane_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_plane_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_plane_translator", "e04", r.e04, 0.0, 1.0);
        check("wedge_plane_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_plane_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_plane_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_plane_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_plane_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_plane_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_plane_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_plane_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_plane_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.35852769877499086,
            e02: -1.5265850701359425,
            e03: 0.8235922955341847,
            e04: 0.1726364415613355,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.5053416394196569,
            e01: 0.918275023776748,
            e02: 0.6352740193792692,
            e03: -2.0408262175846996,
            e04: 0.8164058634857703,
        };
        let r = lib::wedge_plane_translator(a0, a1);
        check("wedge_plane_translator", "s", r.s, 0.0, 1.0);
        check("wedge_plane_translator", "e01", r.e01, 0.1811789750763, 1.0);
        check("wedge_plane_translator", "e02", r.e02, 0.7714470020561, 1.0);
        check(
            "wedge_plane_translator",
            "e03",
            r.e03,
            -0.4161954808386,
            1.0,
        );
        check(
            "wedge_plane_translator",
            "e04",
            r.e04,
            -0.08724038240218,
            1.0,
        );
        check("wedge_plane_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_plane_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_plane_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_plane_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_plane_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_plane_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_plane_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_plane_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_plane_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.4895459311945081,
            e01: -0.8893484573849978,
            e02: 1.1519924351136723,
            e03: 1.6923810592714201,
            e04: -0.6566938174161222,
            e12: 0.19293318699871043,
            e13: -0.0919924419036774,
            e14: -1.2220014814285662,
            e23: -0.09941237536330098,
            e24: -1.007276929135875,
            e34: 0.9319179636043088,
            e0123: 0.57610866934712,
            e0124: 0.27908963127015946,
            e0134: 0.6899166774751903,
            e0234: -0.07443136385972295,
            e1234: 1.1987004327366493,
        };
        let r = lib::wedge_plane_motor(a0, a1);
        check("wedge_plane_motor", "s", r.s, 0.0, 1.0);
        check("wedge_plane_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_plane_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_plane_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_plane_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_plane_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_plane_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_plane_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_plane_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_plane_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_plane_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_plane_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_plane_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_plane_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_plane_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_plane_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.802546982382513,
            e02: 1.1509158317049943,
            e03: 0.4682444716144226,
            e04: 0.9623284542512209,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.7254377394497746,
            e01: 0.029624131028864548,
            e02: 1.7369510466583866,
            e03: -0.5319613547833336,
            e04: 0.07984531001930495,
            e12: 0.47223699659265617,
            e13: 0.5789665333596843,
            e14: -0.5542814384780638,
            e23: 0.25448099495746795,
            e24: -0.06861681664295555,
            e34: -1.254737099761397,
            e0123: -0.4730423619267364,
            e0124: 1.0219407291577545,
            e0134: 0.7781074674752028,
            e0234: -0.5117598620298495,
            e1234: -0.5753911915045891,
        };
        let r = lib::wedge_plane_motor(a0, a1);
        check("wedge_plane_motor", "s", r.s, 0.0, 1.167073045176);
        check(
            "wedge_plane_motor",
            "e01",
            r.e01,
            0.5821978687018,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e02",
            r.e02,
            0.834917779249,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e03",
            r.e03,
            0.3396822109978,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e04",
            r.e04,
            0.6981093784602,
            1.167073045176,
        );
        check("wedge_plane_motor", "e12", r.e12, 0.0, 1.167073045176);
        check("wedge_plane_motor", "e13", r.e13, 0.0, 1.167073045176);
        check("wedge_plane_motor", "e14", r.e14, 0.0, 1.167073045176);
        check("wedge_plane_motor", "e23", r.e23, 0.0, 1.167073045176);
        check("wedge_plane_motor", "e24", r.e24, 0.0, 1.167073045176);
        check("wedge_plane_motor", "e34", r.e34, 0.0, 1.167073045176);
        check(
            "wedge_plane_motor",
            "e0123",
            r.e0123,
            -0.2409864317479,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e0124",
            r.e0124,
            1.037310162598,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e0134",
            r.e0134,
            -0.1902902846998,
            1.167073045176,
        );
        check(
            "wedge_plane_motor",
            "e0234",
            r.e0234,
            -1.167073045176,
            1.167073045176,
        );
        check("wedge_plane_motor", "e1234", r.e1234, 0.0, 1.167073045176);
    }
}

#[test]
fn wedge_line_hyperplane_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.0727745801358752,
            e1: 0.12993632854776518,
            e2: 0.14511205076915573,
            e3: 0.4383569818368919,
            e4: 0.16614849770692444,
        };
        let r = lib::wedge_line_hyperplane(a0, a1);
        check("wedge_line_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_line_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_line_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_line_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_line_hyperplane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.8545739009674204,
            e013: -1.0002281871648628,
            e014: 0.4585572874633563,
            e023: 0.0995484320618785,
            e024: -0.30210976725158256,
            e034: -1.3881202790751592,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.7378830016139948,
            e1: -2.016714913510779,
            e2: -0.4831484239642093,
            e3: 1.8416661790284397,
            e4: 0.08087457687557731,
        };
        let r = lib::wedge_line_hyperplane(a0, a1);
        check(
            "wedge_line_hyperplane",
            "e0123",
            r.e0123,
            0.889820371103,
            1.874040389673,
        );
        check(
            "wedge_line_hyperplane",
            "e0124",
            r.e0124,
            0.8999338065184,
            1.874040389673,
        );
        check(
            "wedge_line_hyperplane",
            "e0134",
            r.e0134,
            1.874040389673,
            1.874040389673,
        );
        check(
            "wedge_line_hyperplane",
            "e0234",
            r.e0234,
            1.235104403131,
            1.874040389673,
        );
        check(
            "wedge_line_hyperplane",
            "e1234",
            r.e1234,
            0.0,
            1.874040389673,
        );
    }
}

#[test]
fn wedge_line_plane_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 1.3568260335766906,
            e02: 0.606565172726322,
            e03: 0.5521616957036717,
            e04: -0.17352445585363174,
            e12: 0.85666584700169,
            e13: -1.5564136630946477,
            e14: -0.8447195188872396,
            e23: 1.1575799057217648,
            e24: -0.29486463241326094,
            e34: -2.1166723953487474,
        };
        let r = lib::wedge_line_plane(a0, a1);
        check("wedge_line_plane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.8604682826345513,
            e013: -2.23547398065348,
            e014: 1.6272436306132392,
            e023: -0.06745072571067487,
            e024: -0.7669292731426212,
            e034: -0.16556641376911643,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 1.6354764772969501,
            e02: 0.7266011636021769,
            e03: -0.11923837659833778,
            e04: 0.9275243003193314,
            e12: -0.8318352231806436,
            e13: 0.44073883177947537,
            e14: -0.8505151970426321,
            e23: -1.4928621589287743,
            e24: 0.6581327692606508,
            e34: -0.9601902288377815,
        };
        let r = lib::wedge_line_plane(a0, a1);
        check("wedge_line_plane", "e01234", r.e01234, 0.4013088331274, 1.0);
    }
}

#[test]
fn wedge_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.0152903993336455,
            e12: 1.986645845408029,
            e13: 1.3719976384234085,
            e14: 0.9599915174429704,
            e23: -0.40557772621618976,
            e24: -2.2529534828674684,
            e34: -0.6775499373351528,
            e1234: 0.2615311912327162,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_rotor", "e3", r.e3, 0.0, 1.0);
        check("wedge_line_rotor", "e4", r.e4, 0.0, 1.0);
        check("wedge_line_rotor", "e012", r.e012, 0.0, 1.0);
        check("wedge_line_rotor", "e013", r.e013, 0.0, 1.0);
        check("wedge_line_rotor", "e014", r.e014, 0.0, 1.0);
        check("wedge_line_rotor", "e023", r.e023, 0.0, 1.0);
        check("wedge_line_rotor", "e024", r.e024, 0.0, 1.0);
        check("wedge_line_rotor", "e034", r.e034, 0.0, 1.0);
        check("wedge_line_rotor", "e123", r.e123, 0.0, 1.0);
        check("wedge_line_rotor", "e124", r.e124, 0.0, 1.0);
        check("wedge_line_rotor", "e134", r.e134, 0.0, 1.0);
        check("wedge_line_rotor", "e234", r.e234, 0.0, 1.0);
        check("wedge_line_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 1.4864765522332333,
            e013: -0.5017072638893111,
            e014: -1.870471115321739,
            e023: -1.23222976402809,
            e024: 0.437081172367019,
            e034: 0.48773769298773856,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.346155479201386,
            e12: 1.829255015339658,
            e13: -1.6333594092033812,
            e14: 1.0467047427899447,
            e23: -1.1262466220725345,
            e24: 0.9655875924810583,
            e34: -0.832074432840973,
            e1234: 0.361956345743729,
        };
        let r = lib::wedge_line_rotor(a0, a1);
        check("wedge_line_rotor", "e0", r.e0, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e1", r.e1, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e2", r.e2, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e3", r.e3, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e4", r.e4, 0.0, 1.670521478578);
        check(
            "wedge_line_rotor",
            "e012",
            r.e012,
            0.5145520032599,
            1.670521478578,
        );
        check(
            "wedge_line_rotor",
            "e013",
            r.e013,
            -0.1736687183504,
            1.670521478578,
        );
        check(
            "wedge_line_rotor",
            "e014",
            r.e014,
            -0.6474738252565,
            1.670521478578,
        );
        check(
            "wedge_line_rotor",
            "e023",
            r.e023,
            -0.4265430844534,
            1.670521478578,
        );
        check(
            "wedge_line_rotor",
            "e024",
            r.e024,
            0.1512980426706,
            1.670521478578,
        );
        check(
            "wedge_line_rotor",
            "e034",
            r.e034,
            0.1688330748407,
            1.670521478578,
        );
        check("wedge_line_rotor", "e123", r.e123, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e124", r.e124, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e134", r.e134, 0.0, 1.670521478578);
        check("wedge_line_rotor", "e234", r.e234, 0.0, 1.670521478578);
        check(
            "wedge_line_rotor",
            "e01234",
            r.e01234,
            1.670521478578,
            1.670521478578,
        );
    }
}

#[test]
fn wedge_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.7494836429238572,
            e01: -1.2263376828405597,
            e02: -0.24221122419827454,
            e03: 0.9035043103419743,
            e04: 1.4865551142981503,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_translator", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_translator", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_translator", "e3", r.e3, 0.0, 1.0);
        check("wedge_line_translator", "e4", r.e4, 0.0, 1.0);
        check("wedge_line_translator", "e012", r.e012, 0.0, 1.0);
        check("wedge_line_translator", "e013", r.e013, 0.0, 1.0);
        check("wedge_line_translator", "e014", r.e014, 0.0, 1.0);
        check("wedge_line_translator", "e023", r.e023, 0.0, 1.0);
        check("wedge_line_translator", "e024", r.e024, 0.0, 1.0);
        check("wedge_line_translator", "e034", r.e034, 0.0, 1.0);
        check("wedge_line_translator", "e123", r.e123, 0.0, 1.0);
        check("wedge_line_translator", "e124", r.e124, 0.0, 1.0);
        check("wedge_line_translator", "e134", r.e134, 0.0, 1.0);
        check("wedge_line_translator", "e234", r.e234, 0.0, 1.0);
        check("wedge_line_translator", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 2.8872563447768207,
            e013: 1.2249603473177295,
            e014: 0.9356225055277565,
            e023: -0.33481134387807154,
            e024: 0.18948941488454385,
            e034: -1.6030844021543507,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.4312541425819671,
            e01: 0.45171381108714126,
            e02: 0.817008161422455,
            e03: -2.4618406572703995,
            e04: -0.5042756042732605,
        };
        let r = lib::wedge_line_translator(a0, a1);
        check("wedge_line_translator", "e0", r.e0, 0.0, 4.132397604158);
        check("wedge_line_translator", "e1", r.e1, 0.0, 4.132397604158);
        check("wedge_line_translator", "e2", r.e2, 0.0, 4.132397604158);
        check("wedge_line_translator", "e3", r.e3, 0.0, 4.132397604158);
        check("wedge_line_translator", "e4", r.e4, 0.0, 4.132397604158);
        check(
            "wedge_line_translator",
            "e012",
            r.e012,
            4.132397604158,
            4.132397604158,
        );
        check(
            "wedge_line_translator",
            "e013",
            r.e013,
            1.753229571597,
            4.132397604158,
        );
        check(
            "wedge_line_translator",
            "e014",
            r.e014,
            1.33911358693,
            4.132397604158,
        );
        check(
            "wedge_line_translator",
            "e023",
            r.e023,
            -0.4792001229089,
            4.132397604158,
        );
        check(
            "wedge_line_translator",
            "e024",
            r.e024,
            0.2712075100289,
            4.132397604158,
        );
        check(
            "wedge_line_translator",
            "e034",
            r.e034,
            -2.294421191492,
            4.132397604158,
        );
        check("wedge_line_translator", "e123", r.e123, 0.0, 4.132397604158);
        check("wedge_line_translator", "e124", r.e124, 0.0, 4.132397604158);
        check("wedge_line_translator", "e134", r.e134, 0.0, 4.132397604158);
        check("wedge_line_translator", "e234", r.e234, 0.0, 4.132397604158);
        check(
            "wedge_line_translator",
            "e01234",
            r.e01234,
            0.0,
            4.132397604158,
        );
    }
}

#[test]
fn wedge_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.7604134682416512,
            e01: 1.5196603712079426,
            e02: 0.2349713888180516,
            e03: 2.193900929498253,
            e04: -0.7764396766472234,
            e12: 0.5585497048665284,
            e13: 1.0838492110777684,
            e14: 0.9797105606035309,
            e23: 0.7326719103125969,
            e24: -0.004297739211921503,
            e34: 0.4944951192310991,
            e0123: -0.47629662246742566,
            e0124: -1.5184654801888742,
            e0134: 0.10716099409733834,
            e0234: 0.9117263390820955,
            e1234: 0.6928534506987046,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "e0", r.e0, 0.0, 1.0);
        check("wedge_line_motor", "e1", r.e1, 0.0, 1.0);
        check("wedge_line_motor", "e2", r.e2, 0.0, 1.0);
        check("wedge_line_motor", "e3", r.e3, 0.0, 1.0);
        check("wedge_line_motor", "e4", r.e4, 0.0, 1.0);
        check("wedge_line_motor", "e012", r.e012, 0.0, 1.0);
        check("wedge_line_motor", "e013", r.e013, 0.0, 1.0);
        check("wedge_line_motor", "e014", r.e014, 0.0, 1.0);
        check("wedge_line_motor", "e023", r.e023, 0.0, 1.0);
        check("wedge_line_motor", "e024", r.e024, 0.0, 1.0);
        check("wedge_line_motor", "e034", r.e034, 0.0, 1.0);
        check("wedge_line_motor", "e123", r.e123, 0.0, 1.0);
        check("wedge_line_motor", "e124", r.e124, 0.0, 1.0);
        check("wedge_line_motor", "e134", r.e134, 0.0, 1.0);
        check("wedge_line_motor", "e234", r.e234, 0.0, 1.0);
        check("wedge_line_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.6797592856424393,
            e013: 0.4626889078012188,
            e014: -0.4640939372226315,
            e023: -0.8196138111075209,
            e024: -1.838000889563725,
            e034: -0.6863843583939283,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.5082796023653854,
            e01: -0.28122673066537085,
            e02: -1.0982679643323496,
            e03: 1.2612551169951995,
            e04: 0.4725299037139327,
            e12: 1.5252926347656175,
            e13: -0.2179573445585941,
            e14: 2.4514645860542963,
            e23: 0.09298955965954354,
            e24: 0.17413072793121637,
            e34: -1.5072046981068592,
            e0123: -1.175120137395396,
            e0124: -0.6939508663149433,
            e0134: -1.1666579441514384,
            e0234: 0.929620028593124,
            e1234: -0.7483971408875796,
        };
        let r = lib::wedge_line_motor(a0, a1);
        check("wedge_line_motor", "e0", r.e0, 0.0, 2.555984890115);
        check("wedge_line_motor", "e1", r.e1, 0.0, 2.555984890115);
        check("wedge_line_motor", "e2", r.e2, 0.0, 2.555984890115);
        check("wedge_line_motor", "e3", r.e3, 0.0, 2.555984890115);
        check("wedge_line_motor", "e4", r.e4, 0.0, 2.555984890115);
        check(
            "wedge_line_motor",
            "e012",
            r.e012,
            -0.3455077794105,
            2.555984890115,
        );
        check(
            "wedge_line_motor",
            "e013",
            r.e013,
            0.2351753340761,
            2.555984890115,
        );
        check(
            "wedge_line_motor",
            "e014",
            r.e014,
            -0.2358894818717,
            2.555984890115,
        );
        check(
            "wedge_line_motor",
            "e023",
            r.e023,
            -0.4165929820029,
            2.555984890115,
        );
        check(
            "wedge_line_motor",
            "e024",
            r.e024,
            -0.9342183612947,
            2.555984890115,
        );
        check(
            "wedge_line_motor",
            "e034",
            r.e034,
            -0.3488751687543,
            2.555984890115,
        );
        check("wedge_line_motor", "e123", r.e123, 0.0, 2.555984890115);
        check("wedge_line_motor", "e124", r.e124, 0.0, 2.555984890115);
        check("wedge_line_motor", "e134", r.e134, 0.0, 2.555984890115);
        check("wedge_line_motor", "e234", r.e234, 0.0, 2.555984890115);
        check(
            "wedge_line_motor",
            "e01234",
            r.e01234,
            -2.555984890115,
            2.555984890115,
        );
    }
}

#[test]
fn wedge_point_hyperplane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.43215617580749704,
            e1: 0.5231055996663744,
            e2: -0.10666787308483512,
            e3: 0.8068223403699941,
            e4: -1.304653588429331,
        };
        let r = lib::wedge_point_hyperplane(a0, a1);
        check("wedge_point_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.3582818524400041,
            e0124: -1.9743520355617221,
            e0134: 0.10859409869086663,
            e0234: -0.7703290288533832,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.3975640944084347,
            e1: -0.6236841301039139,
            e2: -0.570133757809185,
            e3: -0.2556171234700222,
            e4: -1.2561451914451416,
        };
        let r = lib::wedge_point_hyperplane(a0, a1);
        check(
            "wedge_point_hyperplane",
            "e01234",
            r.e01234,
            -1.497087365989,
            1.497087365989,
        );
    }
}

#[test]
fn wedge_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.5182563014897212,
            e12: 0.48442916703604966,
            e13: -0.9771947666285448,
            e14: 1.1519311386300746,
            e23: -1.4685302677397134,
            e24: 1.0160981580784703,
            e34: 0.35264481074618764,
            e1234: 0.23445689208681897,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check("wedge_point_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_point_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_point_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_point_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_point_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.1850184462977322,
            e0124: 1.052490277758671,
            e0134: -0.5731361337998948,
            e0234: 0.20268967216680253,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.0412006436681585,
            e12: 1.5936645772488283,
            e13: 0.25106245224987805,
            e14: 0.36758930972469894,
            e23: -0.7061139968163113,
            e24: -0.8002046248169361,
            e34: 0.958461786240273,
            e1234: 0.7652070127410031,
        };
        let r = lib::wedge_point_rotor(a0, a1);
        check(
            "wedge_point_rotor",
            "e0123",
            r.e0123,
            1.233841969044,
            1.233841969044,
        );
        check(
            "wedge_point_rotor",
            "e0124",
            r.e0124,
            -1.095853554657,
            1.233841969044,
        );
        check(
            "wedge_point_rotor",
            "e0134",
            r.e0134,
            0.5967497114219,
            1.233841969044,
        );
        check(
            "wedge_point_rotor",
            "e0234",
            r.e0234,
            -0.211040617125,
            1.233841969044,
        );
        check("wedge_point_rotor", "e1234", r.e1234, 0.0, 1.233841969044);
    }
}

#[test]
fn wedge_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.2681206037328987,
            e01: -0.07363385195970534,
            e02: 0.42544105913167535,
            e03: 0.027639530581300323,
            e04: -1.3251425791707174,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check("wedge_point_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_point_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_point_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_point_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_point_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.686007794454417,
            e0124: -0.6589703992923327,
            e0134: -1.0228650535997097,
            e0234: 0.5964246823068169,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.5104658049412645,
            e01: -0.5329521318494547,
            e02: -1.2151063483743838,
            e03: -0.10518130621135878,
            e04: 0.8174361004094269,
        };
        let r = lib::wedge_point_translator(a0, a1);
        check(
            "wedge_point_translator",
            "e0123",
            r.e0123,
            0.3501835209922,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e0124",
            r.e0124,
            0.3363818553072,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e0134",
            r.e0134,
            0.5221376329321,
            1.0,
        );
        check(
            "wedge_point_translator",
            "e0234",
            r.e0234,
            -0.3044544055406,
            1.0,
        );
        check("wedge_point_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.1640222415100402,
            e01: -1.6469912086548417,
            e02: 0.11755526799036785,
            e03: -0.3054668925826855,
            e04: -0.9410749176705048,
            e12: -1.4422995871923774,
            e13: 0.14011147760476853,
            e14: 1.3398847458174705,
            e23: -0.24689516606365655,
            e24: -1.9061582988218255,
            e34: -1.006932949938765,
            e0123: -0.6846832508519446,
            e0124: -0.9325249153632922,
            e0134: 0.504764122580559,
            e0234: 0.12530935872113202,
            e1234: -1.1699789999059942,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_point_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_point_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_point_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_point_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.4032748822260668,
            e0124: -0.5651789603083673,
            e0134: -0.8166371723749162,
            e0234: -0.6795874129172051,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.27619844086160766,
            e01: 0.158231288340648,
            e02: -0.09842108969085857,
            e03: 1.5399182855743159,
            e04: 0.6255845268534649,
            e12: -1.4531338664880922,
            e13: -0.16271489073609322,
            e14: -1.2216597366440112,
            e23: -0.8641867757602986,
            e24: 0.455475140255779,
            e34: -1.2496260078487158,
            e0123: -0.21137042202102357,
            e0124: -1.2998546204091916,
            e0134: 0.17362046327605246,
            e0234: 0.163640056715841,
            e1234: 0.16038999447563035,
        };
        let r = lib::wedge_point_motor(a0, a1);
        check("wedge_point_motor", "e0123", r.e0123, -0.1113838937095, 1.0);
        check("wedge_point_motor", "e0124", r.e0124, 0.156101547645, 1.0);
        check("wedge_point_motor", "e0134", r.e0134, 0.2255539137596, 1.0);
        check("wedge_point_motor", "e0234", r.e0234, 0.1877009838769, 1.0);
        check("wedge_point_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_hyperplane_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.7294486041336417,
            e1: 0.9210834770313553,
            e2: -0.7638304589668357,
            e3: -1.3746844465304626,
            e4: -1.6952648229982676,
        };
        let r = lib::wedge_direction_hyperplane(a0, a1);
        check("wedge_direction_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.5996717892364055,
            e0124: 0.5938581468932113,
            e0134: 0.32616929852707793,
            e0234: 0.7658848825256572,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::wedge_direction_hyperplane(a0, a1);
        check("wedge_direction_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.3357260475065235,
            e12: 0.44893275268613236,
            e13: 0.5680974928459864,
            e14: -0.8191291963818326,
            e23: -0.7366763692498012,
            e24: -1.9738316564462368,
            e34: -0.7950366601697395,
            e1234: 0.5656100184126007,
        };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_rotor", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.4674865628619137,
            e0124: -0.0175562080865086,
            e0134: 0.386287780932477,
            e0234: -0.07477213648556837,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_direction_rotor(a0, a1);
        check("wedge_direction_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_rotor", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.44211939221359126,
            e01: 0.49045675432322855,
            e02: -0.6691593433784233,
            e03: 1.398384616419787,
            e04: -2.223384968239341,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_translator", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.3452609914646468,
            e0124: -1.3139827262205852,
            e0134: -0.3645175885919827,
            e0234: -0.2895748031921118,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::wedge_direction_translator(a0, a1);
        check("wedge_direction_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_translator", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn wedge_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.1080675668214745,
            e01: 0.4489204317503866,
            e02: 1.6008816344316774,
            e03: 0.8732274966252102,
            e04: -1.443517845475657,
            e12: -0.3433865573823061,
            e13: -1.2191658663388538,
            e14: 0.22828341633933993,
            e23: 0.7384134907577622,
            e24: -1.169106697758258,
            e34: 0.10754534257653192,
            e0123: 0.39585791196303194,
            e0124: 2.147295411820562,
            e0134: 1.7789894603269762,
            e0234: 0.983318645444341,
            e1234: 0.7130415968207787,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_motor", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.1603332847865951,
            e0124: 0.24851868507993088,
            e0134: 1.364275594495758,
            e0234: -1.2168841771864096,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_direction_motor(a0, a1);
        check("wedge_direction_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_direction_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_direction_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_direction_motor", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_hyperplane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.40681538116758437,
            e1: -0.4667401075209253,
            e2: 1.3780986400567437,
            e3: -0.5829448108683365,
            e4: -0.5625837238227913,
        };
        let r = lib::wedge_rotor_hyperplane(a0, a1);
        check("wedge_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.3704789976075042,
            e12: -1.5054879670450292,
            e13: -0.061725937384383235,
            e14: 1.1397224506550074,
            e23: 1.3486133396949647,
            e24: 0.9796825485364732,
            e34: -0.7039257495961285,
            e1234: 0.5594281585872664,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::wedge_rotor_hyperplane(a0, a1);
        check("wedge_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_rotor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.850627138939393,
            e02: 0.7823749217603889,
            e03: 1.093646655720757,
            e04: 0.8623464335151861,
            e12: -1.5782603626191323,
            e13: 1.4384976802049159,
            e14: -0.9608333311209273,
            e23: 1.6762144581607912,
            e24: -1.9875654056287992,
            e34: 1.674839238522582,
        };
        let r = lib::wedge_rotor_plane(a0, a1);
        check("wedge_rotor_plane", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.745406002261116,
            e12: 0.20849351656891393,
            e13: -1.1751642686141803,
            e14: -1.2127371335089558,
            e23: -0.16636659199366366,
            e24: -0.7893911545348018,
            e34: -1.203937811627868,
            e1234: 0.8589910562556747,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::wedge_rotor_plane(a0, a1);
        check("wedge_rotor_plane", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.7595303712575637,
            e013: -0.16459773193901944,
            e014: 0.4982984276821325,
            e023: -0.1583811612261605,
            e024: 0.02094900774880019,
            e034: 0.29429235855066954,
            e123: -1.7827945171531743,
            e124: -1.0366009704208454,
            e134: -0.26577873823505305,
            e234: -0.08738842713786503,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.25533361457829495,
            e12: 0.8399930076758572,
            e13: 0.252576842986156,
            e14: -0.6628774293112192,
            e23: 1.9510834632009133,
            e24: -0.3826358193668282,
            e34: -0.12625920648036631,
            e1234: 1.2253795265071872,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::wedge_rotor_line(a0, a1);
        check("wedge_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.5584289257136912,
            e0124: 1.5640659916010118,
            e0134: -0.06880794826817256,
            e0234: 1.543364787581084,
            e1234: 1.270784526960507,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2975158288120973,
            e12: 0.9595298690132,
            e13: 0.29560447632387843,
            e14: 1.7048547891600239,
            e23: 0.6209608620971563,
            e24: 0.3111631649461783,
            e34: 1.7870656284887618,
            e1234: -0.20803379076479073,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_rotor_point(a0, a1);
        check("wedge_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.8006112212570262,
            e0124: 0.6057747428363984,
            e0134: 0.7010397745036779,
            e0234: -0.9635277753326063,
        };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.3476037389343942,
            e12: -0.15516117140552665,
            e13: -0.6101582080751038,
            e14: -1.2594857446813648,
            e23: -0.18438250157057998,
            e24: -0.20179760279800227,
            e34: 1.3229638651386795,
            e1234: 0.567214776444556,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::wedge_rotor_direction(a0, a1);
        check("wedge_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.6766925319923314,
            e12: 0.9600134432933151,
            e13: 0.3583289158754371,
            e14: -0.782095243827602,
            e23: -1.4718515750187837,
            e24: -0.22481345656033788,
            e34: 0.4059738994399124,
            e1234: -0.04450255856821886,
        };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.5230395204573726,
            e12: -0.08234629013534553,
            e13: 0.3715450151872988,
            e14: -0.5121508022095974,
            e23: 1.3356104841205843,
            e24: -0.019420355714075153,
            e34: 0.006670019310406774,
            e1234: 0.08189774023726398,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_rotor_rotor(a0, a1);
        check("wedge_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.166136824593194,
            e01: -1.670633278242125,
            e02: -1.4981560520280526,
            e03: -2.0519377079523817,
            e04: -1.4193004549650157,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_translator", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.4712179586274425,
            e12: -0.3638137045244154,
            e13: -2.18617331039682,
            e14: 0.013568425910739755,
            e23: 0.18922122176331882,
            e24: -0.41681908761012626,
            e34: 0.7485338118588721,
            e1234: -0.6667192858636045,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::wedge_rotor_translator(a0, a1);
        check("wedge_rotor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_translator", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.17297564803908452,
            e01: 2.1769520599292815,
            e02: -0.6415467761255008,
            e03: -0.21450674446181217,
            e04: 0.23861727171286023,
            e12: -2.737094949933331,
            e13: -1.51540333933306,
            e14: -2.193901192990082,
            e23: -0.87273436737691,
            e24: -0.5586267432542983,
            e34: 0.4864566721311445,
            e0123: 1.0036819182194123,
            e0124: 0.46111703018423794,
            e0134: 0.44327908638531116,
            e0234: -0.08596888455506377,
            e1234: 0.697904773028597,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.39565309717428687,
            e12: -1.0524894329866763,
            e13: -0.22826263523461635,
            e14: 0.5018887596838991,
            e23: -0.13447195908752974,
            e24: -0.30915164411557056,
            e34: -0.6590030826860829,
            e1234: -1.0804440956343109,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_rotor_motor(a0, a1);
        check("wedge_rotor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_translator_hyperplane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.6001126721337883,
            e1: 0.14859642401186285,
            e2: 0.5658335057576025,
            e3: -0.9000868872244867,
            e4: -1.9475691924971283,
        };
        let r = lib::wedge_translator_hyperplane(a0, a1);
        check("wedge_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.42070440419692506,
            e01: 0.9611033747916615,
            e02: 1.027535438827141,
            e03: -0.1266979032013806,
            e04: -0.002407321151551543,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::wedge_translator_hyperplane(a0, a1);
        check("wedge_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_translator_hyperplane", "e01234", r.e01234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Plane {
            e01: -1.102880353347253,
            e02: -1.5003158704324442,
            e03: 1.671706144934935,
            e04: -0.9720959414093965,
            e12: -0.2096105159760286,
            e13: 1.1581795151353222,
            e14: -0.20994887027593975,
            e23: -0.3726048894708886,
            e24: 0.5063717258932235,
            e34: -0.8680481310813565,
        };
        let r = lib::wedge_translator_plane(a0, a1);
        check("wedge_translator_plane", "s", r.s, 0.0, 1.0);
        check("wedge_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3277858646216495,
            e01: -1.3013264754528906,
            e02: 0.8574255650436251,
            e03: 0.17758437108805541,
            e04: -1.1046458169953788,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::wedge_translator_plane(a0, a1);
        check("wedge_translator_plane", "s", r.s, 0.0, 1.0);
        check("wedge_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_plane", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.06974533496103935,
            e013: 0.080751919829901,
            e014: -0.17965781458522045,
            e023: -1.2042259033717642,
            e024: -0.7122764774541126,
            e034: 0.6800619070159377,
            e123: -1.706388817334226,
            e124: -0.5292313232350743,
            e134: 0.2255543042646124,
            e234: -1.6515948020272504,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_translator_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_translator_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_translator_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_translator_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_translator_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_translator_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_translator_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_translator_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_translator_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.6374083263141108,
            e01: -2.427677912401754,
            e02: 1.2893412163118154,
            e03: -0.3755182868951544,
            e04: -0.9010600760586344,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::wedge_translator_line(a0, a1);
        check("wedge_translator_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_translator_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_translator_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_translator_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_translator_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_translator_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_translator_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_translator_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_translator_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_translator_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_translator_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_translator_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_translator_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_translator_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_translator_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_translator_line", "e01234", r.e01234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.6262838829886289,
            e0124: 1.2481169513353831,
            e0134: -1.721551870572375,
            e0234: -0.3143506701882084,
            e1234: -0.19479695186874696,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.3532319442745782,
            e01: 0.32390558278441595,
            e02: -0.21108641733920488,
            e03: 1.1270800203647597,
            e04: -0.3679198482283702,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_translator_point(a0, a1);
        check("wedge_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_point", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.7685288465674205,
            e0124: -0.4758033422625121,
            e0134: 0.6620492786854222,
            e0234: 1.2258716070668227,
        };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3588579404482454,
            e01: -0.25842418487109176,
            e02: -1.5488037945452788,
            e03: -1.7736172526111864,
            e04: -0.1259897980101855,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::wedge_translator_direction(a0, a1);
        check("wedge_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_direction", "e0234", r.e0234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.7875673353010966,
            e12: -0.7082910401639994,
            e13: 0.6375237779700434,
            e14: 0.8457575442904245,
            e23: -1.2750554283940436,
            e24: -1.1260633808369014,
            e34: -0.11276201910958,
            e1234: 0.8105865225905943,
        };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_rotor", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.3778098233676309,
            e01: 0.3166224718136298,
            e02: 1.0316155551744333,
            e03: -0.8884815359763896,
            e04: 0.7123153529828263,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_translator_rotor(a0, a1);
        check("wedge_translator_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_rotor", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.3914909106920125,
            e01: 0.4140418021793736,
            e02: 1.1160884140445686,
            e03: 0.6176018355804352,
            e04: 0.3968907384298448,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_translator", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.12407463147984814,
            e01: -1.7056265073643964,
            e02: -0.5278475113046511,
            e03: 0.84749774630179,
            e04: 0.4950792928147724,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::wedge_translator_translator(a0, a1);
        check("wedge_translator_translator", "s", r.s, 0.0, 1.0);
        check("wedge_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_translator", "e04", r.e04, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.041635485409485876,
            e01: 0.44462936819327337,
            e02: -1.2914482831090615,
            e03: -0.570007854379209,
            e04: 0.1180909917467443,
            e12: -2.288984501708972,
            e13: -0.6933958886670704,
            e14: -0.8633449033723619,
            e23: -0.5714788183909187,
            e24: -1.0155745116046933,
            e34: 0.6912704815882119,
            e0123: -0.6503791849611817,
            e0124: -0.41229214622188975,
            e0134: 0.37211645071263705,
            e0234: 0.7214889272996561,
            e1234: -1.1308526844864035,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.27065562093017603,
            e01: 0.40249676432789766,
            e02: -1.0031306753473217,
            e03: -0.9559050637404808,
            e04: 0.5747361012668156,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_translator_motor(a0, a1);
        check("wedge_translator_motor", "s", r.s, 0.0, 1.0);
        check("wedge_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_hyperplane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.8284612134594713,
            e1: -0.40824132789056483,
            e2: 2.3771761743099,
            e3: -1.333142653769748,
            e4: 1.5292256762520504,
        };
        let r = lib::wedge_motor_hyperplane(a0, a1);
        check("wedge_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -2.5024230602040443,
            e01: -0.07637542206736843,
            e02: -0.2224144603661388,
            e03: 1.5114433235686136,
            e04: 0.1695534710607093,
            e12: 0.21838750063761442,
            e13: 0.05680307627610436,
            e14: -1.0821892279061633,
            e23: -0.7228256858935055,
            e24: 0.5422028102821098,
            e34: 1.5045817919983133,
            e0123: -0.32947464170680096,
            e0124: -0.6641342868889839,
            e0134: 0.9086095877749338,
            e0234: -0.37911427330089625,
            e1234: 1.1315614540770238,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::wedge_motor_hyperplane(a0, a1);
        check("wedge_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e012", r.e012, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e014", r.e014, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e023", r.e023, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e024", r.e024, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e034", r.e034, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e124", r.e124, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e134", r.e134, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e234", r.e234, 0.0, 1.0);
        check("wedge_motor_hyperplane", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.7532296453548233,
            e02: 1.109702331883337,
            e03: -0.08856491218014921,
            e04: 0.6407915526830975,
            e12: 0.3036969266545549,
            e13: 0.3092446865017738,
            e14: 0.550168395731734,
            e23: 0.2402628093642658,
            e24: 0.8498923585903212,
            e34: -0.9656721054316029,
        };
        let r = lib::wedge_motor_plane(a0, a1);
        check("wedge_motor_plane", "s", r.s, 0.0, 1.0);
        check("wedge_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.49950792461914195,
            e01: -0.3042672944811088,
            e02: 0.06872636895288972,
            e03: 1.0266147339328286,
            e04: -0.8958447808593231,
            e12: 0.693222922739253,
            e13: 1.4564577570082613,
            e14: -0.2504760000345474,
            e23: -0.3434205091132253,
            e24: 1.8282351401613761,
            e34: -2.0682699356160676,
            e0123: 1.7844847730061137,
            e0124: 0.17852797912292415,
            e0134: 0.4241723087814881,
            e0234: -0.13452950257267327,
            e1234: -0.22640783385707555,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::wedge_motor_plane(a0, a1);
        check("wedge_motor_plane", "s", r.s, 0.0, 1.0);
        check("wedge_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.419600790999436,
            e013: -0.2812506508348094,
            e014: -0.007170976336000506,
            e023: -0.07984770893894687,
            e024: 0.9118675295769932,
            e034: -0.04766435642213413,
            e123: -0.9224872994008952,
            e124: 1.424420685319737,
            e134: 0.19503558066660476,
            e234: 0.20447460567778833,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_motor_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_motor_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_motor_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_motor_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_motor_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_motor_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_motor_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_motor_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.2509093502679338,
            e01: 0.1378019641129503,
            e02: 0.7238198266911693,
            e03: -0.5376403324161764,
            e04: -0.31843236770616123,
            e12: -0.46103607456296897,
            e13: 1.2334092779828585,
            e14: -0.0007671577395021165,
            e23: 0.8375837495707117,
            e24: 0.25636937799461584,
            e34: 0.514846643342866,
            e0123: -0.32147789279843525,
            e0124: -0.39662836041938426,
            e0134: -0.5004478423062507,
            e0234: 0.5164049359220825,
            e1234: 0.9663897245150083,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::wedge_motor_line(a0, a1);
        check("wedge_motor_line", "e0", r.e0, 0.0, 1.0);
        check("wedge_motor_line", "e1", r.e1, 0.0, 1.0);
        check("wedge_motor_line", "e2", r.e2, 0.0, 1.0);
        check("wedge_motor_line", "e3", r.e3, 0.0, 1.0);
        check("wedge_motor_line", "e4", r.e4, 0.0, 1.0);
        check("wedge_motor_line", "e012", r.e012, 0.0, 1.0);
        check("wedge_motor_line", "e013", r.e013, 0.0, 1.0);
        check("wedge_motor_line", "e014", r.e014, 0.0, 1.0);
        check("wedge_motor_line", "e023", r.e023, 0.0, 1.0);
        check("wedge_motor_line", "e024", r.e024, 0.0, 1.0);
        check("wedge_motor_line", "e034", r.e034, 0.0, 1.0);
        check("wedge_motor_line", "e123", r.e123, 0.0, 1.0);
        check("wedge_motor_line", "e124", r.e124, 0.0, 1.0);
        check("wedge_motor_line", "e134", r.e134, 0.0, 1.0);
        check("wedge_motor_line", "e234", r.e234, 0.0, 1.0);
        check("wedge_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.49509881132170636,
            e0124: 0.25271405550600184,
            e0134: 0.15275372930821432,
            e0234: -0.11647101480402296,
            e1234: -2.26697939302382,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.06770844344313787,
            e01: 0.4489105525153197,
            e02: -0.49168892394233715,
            e03: -0.4291454867988401,
            e04: 0.922177802196295,
            e12: 0.4845936230365106,
            e13: 0.4101068449724156,
            e14: -0.6307916812178486,
            e23: -0.8452611734106337,
            e24: 0.8763289892210314,
            e34: 0.7054619569681739,
            e0123: -0.12385197157033155,
            e0124: -0.8353542596040068,
            e0134: -0.8183248472540896,
            e0234: -0.9629007153153897,
            e1234: 0.706503222733033,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_motor_point(a0, a1);
        check("wedge_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.005000687804965586,
            e0124: -0.4751886996698949,
            e0134: 2.685566793619235,
            e0234: 1.6453460402425688,
        };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4966926526087747,
            e01: 0.5098069810594883,
            e02: 0.06619837263192968,
            e03: 2.536788156109517,
            e04: 0.3354565015224786,
            e12: 1.8038060599524526,
            e13: -0.6089355924795454,
            e14: 0.8508523635630039,
            e23: 0.9171720918768923,
            e24: 1.1322632176306096,
            e34: 0.7383747363847755,
            e0123: -1.5168772142767264,
            e0124: -0.5944137369745085,
            e0134: -0.0005579029718622236,
            e0234: 1.9378272473634133,
            e1234: 1.6439637325780716,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::wedge_motor_direction(a0, a1);
        check("wedge_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_direction", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.887915934662074,
            e12: -0.7840764181109046,
            e13: 0.3948081440264836,
            e14: 0.8938713743452906,
            e23: 0.7501139792393255,
            e24: 0.10580507580112115,
            e34: -0.030455679727142602,
            e1234: -0.6338690620818609,
        };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_rotor", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.1334633653545645,
            e01: -0.51972615393443,
            e02: 0.5153889413431275,
            e03: 0.9249822519387763,
            e04: 0.12315318833748944,
            e12: -0.8208695388763154,
            e13: 0.8392320730981765,
            e14: -0.9351394612042453,
            e23: -0.5688788701212933,
            e24: 1.2606196758205945,
            e34: 0.5990012079701522,
            e0123: -0.082108963891719,
            e0124: -2.170003182116135,
            e0134: 0.5783429065622778,
            e0234: -0.38974676810396175,
            e1234: 1.3748689596812107,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_motor_rotor(a0, a1);
        check("wedge_motor_rotor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_rotor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_rotor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_rotor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_rotor", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_rotor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_rotor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_rotor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_rotor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.3100486527403431,
            e01: 1.7572831527937391,
            e02: 0.6111444439009222,
            e03: -0.6129710706667136,
            e04: -0.25243417262640977,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_translator", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 1.031872005279268,
            e01: -0.73168926807031,
            e02: 0.947212918133806,
            e03: -0.29961014273535264,
            e04: 0.3179112650123253,
            e12: -0.48436103823768795,
            e13: -0.6560869720692625,
            e14: -0.49881450986018894,
            e23: -1.9162328635450725,
            e24: 1.205897067190259,
            e34: -1.2714317050486694,
            e0123: -1.0750871411349066,
            e0124: 0.1211698569868712,
            e0134: -0.04052043829573844,
            e0234: 0.05609198948004752,
            e1234: -0.20890683500624097,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::wedge_motor_translator(a0, a1);
        check("wedge_motor_translator", "s", r.s, 0.0, 1.0);
        check("wedge_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_translator", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_translator", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_translator", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_translator", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_translator", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_translator", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_translator", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_translator", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_translator", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_translator", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_translator", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_translator", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn wedge_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.3145506443717418,
            e01: -1.5995364859796104,
            e02: 0.379356472646179,
            e03: -0.19356544915229543,
            e04: -0.020470476010146326,
            e12: 3.5078638905529953,
            e13: 1.1606010672960043,
            e14: -0.010678574908874746,
            e23: -0.5961109794958906,
            e24: 1.401861484631082,
            e34: 0.30189769600885247,
            e0123: -0.3362535630758107,
            e0124: 1.0025033483582968,
            e0134: 0.9033150335411698,
            e0234: -0.008837377437643663,
            e1234: -1.2728644951332555,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.15463547387368776,
            e01: 0.29507479783224905,
            e02: 0.9217730051475238,
            e03: 0.09865738271984296,
            e04: 0.2971612716839678,
            e12: -0.09577381691049335,
            e13: 1.12995251087933,
            e14: -0.056112837756340433,
            e23: -0.2385619324031034,
            e24: 0.3927304228177152,
            e34: -0.48562818885442177,
            e0123: 0.018030981180213516,
            e0124: 0.15615166217337,
            e0134: 0.090731712277505,
            e0234: -0.2337846478753987,
            e1234: -0.37866788641358723,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::wedge_motor_motor(a0, a1);
        check("wedge_motor_motor", "s", r.s, 0.0, 1.0);
        check("wedge_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("wedge_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("wedge_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("wedge_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("wedge_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("wedge_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("wedge_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("wedge_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("wedge_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("wedge_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("wedge_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("wedge_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("wedge_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("wedge_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("wedge_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn join_hyperplane_point_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.2217640517817094,
            e0124: 0.5006764204640303,
            e0134: 1.0494531430133212,
            e0234: -0.78999044449966,
            e1234: 0.28079778012689993,
        };
        let r = lib::join_hyperplane_point(a0, a1);
        check("join_hyperplane_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.027654775964821233,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.438180288197237,
            e0124: -0.8611091683910587,
            e0134: 1.0326686857115015,
            e0234: -0.6446468043896654,
            e1234: 0.19027740274529112,
        };
        let r = lib::join_hyperplane_point(a0, a1);
        check("join_hyperplane_point", "s", r, 0.005262078944089, 1.0);
    }
}

#[test]
fn join_hyperplane_direction_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.7021052247609374,
            e0124: 0.40943678378650283,
            e0134: 0.7598249412654684,
            e0234: -0.11218002709644279,
        };
        let r = lib::join_hyperplane_direction(a0, a1);
        check("join_hyperplane_direction", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.611785001164532,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 1.024662249958935,
            e0124: 0.10121164425507474,
            e0134: 0.04417708145940841,
            e0234: 0.8404390858046175,
        };
        let r = lib::join_hyperplane_direction(a0, a1);
        check("join_hyperplane_direction", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_hyperplane_rotor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.9288371357281681,
            e12: -0.3211689204388502,
            e13: -0.47837830315479674,
            e14: -0.5719175410007349,
            e23: -0.4370607517304855,
            e24: 1.0730660132691703,
            e34: 0.6752412983554132,
            e1234: 2.791209695353113,
        };
        let r = lib::join_hyperplane_rotor(a0, a1);
        check("join_hyperplane_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -1.330271391259451,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.26800000736964774,
            e12: 0.19465893357839162,
            e13: 0.43273145251887407,
            e14: -0.932300449792167,
            e23: 0.8781740008105086,
            e24: 1.055181148797349,
            e34: -0.4697478659780354,
            e1234: -0.4914957968473614,
        };
        let r = lib::join_hyperplane_rotor(a0, a1);
        check("join_hyperplane_rotor", "s", r, 0.6538227974703, 1.0);
    }
}

#[test]
fn join_hyperplane_motor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: -2.1129245410100927,
            e01: 1.0153769043383964,
            e02: -1.6075557896295385,
            e03: 0.7454855678303501,
            e04: 1.4814513406902567,
            e12: -0.13873311773331617,
            e13: -0.8851908008525431,
            e14: 1.2180087868775795,
            e23: 1.3153102828555385,
            e24: 0.9243390223555171,
            e34: 1.3623330538652738,
            e0123: -1.3435046204244678,
            e0124: 0.7260925287637975,
            e0134: -0.9890217810031078,
            e0234: -0.621208919106688,
            e1234: 0.3273950753795098,
        };
        let r = lib::join_hyperplane_motor(a0, a1);
        check("join_hyperplane_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.6975836254225215,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.0037742491965512153,
            e01: 0.6981181661214071,
            e02: -0.5864035300972357,
            e03: -0.18376347712314062,
            e04: 0.1283458386794293,
            e12: 0.9806655022321884,
            e13: -0.7093563989835626,
            e14: 0.3423626308997045,
            e23: 0.3677888204226791,
            e24: -0.35018745272439333,
            e34: -0.8855635457090507,
            e0123: 0.6874850713187182,
            e0124: -0.07549464412917051,
            e0134: -0.04997032738109251,
            e0234: -0.21033508929713407,
            e1234: 0.046553771149032204,
        };
        let r = lib::join_hyperplane_motor(a0, a1);
        check("join_hyperplane_motor", "s", r, -0.03247514845523, 1.0);
    }
}

#[test]
fn join_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: -1.4151044732950966,
            e013: -0.12609806635903303,
            e014: 0.060969290483058214,
            e023: 1.5549315773638384,
            e024: -1.4947859596848478,
            e034: 0.5562303938797598,
            e123: 0.21732488836287947,
            e124: -0.14917813334815638,
            e134: -0.1537607438073972,
            e234: -0.22235608379423355,
        };
        let r = lib::join_plane_line(a0, a1);
        check("join_plane_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -1.8978999836936274,
            e02: -1.1800430736547223,
            e03: 0.5336726125755046,
            e04: -1.7767231313566518,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.09498553977590934,
            e013: -0.13907111836437172,
            e014: -1.3779773133244835,
            e023: 2.546399631870653,
            e024: -0.24526674737519596,
            e034: -0.6479100762930581,
            e123: -0.9022157869236389,
            e124: -0.4349304332777696,
            e134: -0.5802181845600729,
            e234: -0.9565694890248634,
        };
        let r = lib::join_plane_line(a0, a1);
        check("join_plane_line", "s", r, -0.7043073509948, 1.0);
    }
}

#[test]
fn join_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.5524384621244142,
            e0124: 0.6503913215146062,
            e0134: 0.42174260005669567,
            e0234: 0.12783927653977514,
            e1234: -1.2850477471955293,
        };
        let r = lib::join_plane_point(a0, a1);
        check("join_plane_point", "e0", r.e0, 0.0, 1.0);
        check("join_plane_point", "e1", r.e1, 0.0, 1.0);
        check("join_plane_point", "e2", r.e2, 0.0, 1.0);
        check("join_plane_point", "e3", r.e3, 0.0, 1.0);
        check("join_plane_point", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.645235843742132,
            e02: 0.24564442617747245,
            e03: -1.3210440619454937,
            e04: 0.3897191982456293,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.3483588967214067,
            e0124: -0.9308697712377686,
            e0134: 0.8607107971976529,
            e0234: -1.919062501689681,
            e1234: -0.46138509602984706,
        };
        let r = lib::join_plane_point(a0, a1);
        check("join_plane_point", "e0", r.e0, -0.3557188885478, 1.0);
        check("join_plane_point", "e1", r.e1, -0.2977022017269, 1.0);
        check("join_plane_point", "e2", r.e2, -0.1133366771611, 1.0);
        check("join_plane_point", "e3", r.e3, 0.6095100413804, 1.0);
        check("join_plane_point", "e4", r.e4, -0.1798106297072, 1.0);
    }
}

#[test]
fn join_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.48009508516678756,
            e0124: -0.4132594901933881,
            e0134: 1.1021532362644235,
            e0234: -2.0461528272081844,
        };
        let r = lib::join_plane_direction(a0, a1);
        check("join_plane_direction", "e0", r.e0, 0.0, 1.0);
        check("join_plane_direction", "e1", r.e1, 0.0, 1.0);
        check("join_plane_direction", "e2", r.e2, 0.0, 1.0);
        check("join_plane_direction", "e3", r.e3, 0.0, 1.0);
        check("join_plane_direction", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.19061360561742013,
            e02: 1.7320213155583077,
            e03: -0.037210728873722454,
            e04: -1.429959335910129,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.33838669948919087,
            e0124: 0.12217366189543341,
            e0134: -0.4456376856976952,
            e0234: 0.5175283346317613,
        };
        let r = lib::join_plane_direction(a0, a1);
        check(
            "join_plane_direction",
            "e0",
            r.e0,
            1.152539077845,
            1.152539077845,
        );
        check("join_plane_direction", "e1", r.e1, 0.0, 1.152539077845);
        check("join_plane_direction", "e2", r.e2, 0.0, 1.152539077845);
        check("join_plane_direction", "e3", r.e3, 0.0, 1.152539077845);
        check("join_plane_direction", "e4", r.e4, 0.0, 1.152539077845);
    }
}

#[test]
fn join_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.1600481550084428,
            e12: 0.6078586128377863,
            e13: 0.8043778347274699,
            e14: 0.7568854317864256,
            e23: 0.25227642648197063,
            e24: -0.1134662087660746,
            e34: 1.2796093416262169,
            e1234: -0.2695730142816248,
        };
        let r = lib::join_plane_rotor(a0, a1);
        check("join_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_plane_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_plane_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_plane_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_plane_rotor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 1.7558045367032893,
            e02: -0.9226118344227153,
            e03: -0.23841310826178116,
            e04: 0.15497397223997564,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.26690799413960303,
            e12: -0.20822138540795324,
            e13: -0.3900994758770855,
            e14: -2.5340993772117297,
            e23: -1.8317479240869794,
            e24: -1.4828744546135917,
            e34: -0.5370286289491195,
            e1234: 0.35669322994211444,
        };
        let r = lib::join_plane_rotor(a0, a1);
        check("join_plane_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_plane_rotor", "e1", r.e1, 0.6262835913437, 1.0);
        check("join_plane_rotor", "e2", r.e2, -0.3290893952031, 1.0);
        check("join_plane_rotor", "e3", r.e3, -0.08504034164643, 1.0);
        check("join_plane_rotor", "e4", r.e4, 0.05527816671524, 1.0);
    }
}

#[test]
fn join_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.15958431372995388,
            e01: -0.8545993969834336,
            e02: -0.2929064882570052,
            e03: -1.4023181876959414,
            e04: 0.19427858866357145,
            e12: 1.2895828298968701,
            e13: -0.821234194815199,
            e14: 1.122938895341642,
            e23: -0.6364637366992741,
            e24: -1.1783166210917837,
            e34: 0.992239978020856,
            e0123: -1.474785164116879,
            e0124: 0.714308428816056,
            e0134: 0.05852896294582062,
            e0234: 0.9991955648360615,
            e1234: 0.9533325133301995,
        };
        let r = lib::join_plane_motor(a0, a1);
        check("join_plane_motor", "e0", r.e0, 0.0, 1.0);
        check("join_plane_motor", "e1", r.e1, 0.0, 1.0);
        check("join_plane_motor", "e2", r.e2, 0.0, 1.0);
        check("join_plane_motor", "e3", r.e3, 0.0, 1.0);
        check("join_plane_motor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 1.0274724853774917,
            e02: -0.7383668519829708,
            e03: 0.8635748881418562,
            e04: 0.9954735714425357,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.5584546031475301,
            e01: 0.5833391481441536,
            e02: -0.69538170961538,
            e03: 1.0236526004345172,
            e04: -0.08164825451221874,
            e12: -1.1750930866241565,
            e13: -0.6169989368927056,
            e14: -0.2679924905530304,
            e23: -2.9348203646347315,
            e24: -1.0893446074887816,
            e34: -0.4742129664504026,
            e0123: -1.5588643164324483,
            e0124: -1.3975358395517496,
            e0134: 0.7129119233664856,
            e0234: 1.4197752076306993,
            e1234: -0.12901483280955045,
        };
        let r = lib::join_plane_motor(a0, a1);
        check(
            "join_plane_motor",
            "e0",
            r.e0,
            2.330101866017,
            2.330101866017,
        );
        check(
            "join_plane_motor",
            "e1",
            r.e1,
            -0.1325591909174,
            2.330101866017,
        );
        check(
            "join_plane_motor",
            "e2",
            r.e2,
            0.0952602759607,
            2.330101866017,
        );
        check(
            "join_plane_motor",
            "e3",
            r.e3,
            -0.1114139698121,
            2.330101866017,
        );
        check(
            "join_plane_motor",
            "e4",
            r.e4,
            -0.128430856386,
            2.330101866017,
        );
    }
}

#[test]
fn join_line_plane_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.06853905598772363,
            e02: 1.0292603172796855,
            e03: -1.4293376227196377,
            e04: 1.3691945196521509,
            e12: 0.256126379607028,
            e13: 1.2592371277102223,
            e14: 1.0722382386187472,
            e23: 1.6352124167595057,
            e24: -0.26344415795002923,
            e34: 0.2832933898095525,
        };
        let r = lib::join_line_plane(a0, a1);
        check("join_line_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.41741171296104734,
            e013: 0.06826225626948483,
            e014: 0.3966710094747619,
            e023: 0.16702005272023107,
            e024: 0.24996956125965109,
            e034: -0.09196452031922162,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.4172856744053087,
            e02: -0.3660634762287087,
            e03: 0.3131619212428515,
            e04: 1.665066625816102,
            e12: 1.0716064868357154,
            e13: -0.17383918455568842,
            e14: 0.7846108365430188,
            e23: -1.9715874327055798,
            e24: 1.21160209265767,
            e34: 0.7034409997217008,
        };
        let r = lib::join_line_plane(a0, a1);
        check("join_line_plane", "s", r, -1.082452310961, 1.082452310961);
    }
}

#[test]
fn join_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.4120296687701206,
            e013: -2.292593351795427,
            e014: -0.14033732192398787,
            e023: 0.5604701404659836,
            e024: -0.8541420920188015,
            e034: -0.4438185514727978,
            e123: 0.08489467841650712,
            e124: 0.5446320232762235,
            e134: -0.8573409684482508,
            e234: 0.7449596748399526,
        };
        let r = lib::join_line_line(a0, a1);
        check("join_line_line", "e0", r.e0, 0.0, 1.0);
        check("join_line_line", "e1", r.e1, 0.0, 1.0);
        check("join_line_line", "e2", r.e2, 0.0, 1.0);
        check("join_line_line", "e3", r.e3, 0.0, 1.0);
        check("join_line_line", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.008767985389803692,
            e013: 0.10353693744921348,
            e014: -0.5543167533627495,
            e023: 1.0924145756159183,
            e024: 0.6607094996272634,
            e034: 0.0031019687041061697,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.5463919968699049,
            e013: 0.06864943848875,
            e014: 0.6070580071656823,
            e023: -0.8359172356861535,
            e024: -1.7988068717040053,
            e034: -1.639251389026529,
            e123: -1.133011274286821,
            e124: -2.005232787882874,
            e134: -0.9704013470337595,
            e234: 0.09562110761552552,
        };
        let r = lib::join_line_line(a0, a1);
        check("join_line_line", "e0", r.e0, 1.251339738739, 1.442792617355);
        check(
            "join_line_line",
            "e1",
            r.e1,
            0.8271543279832,
            1.442792617355,
        );
        check("join_line_line", "e2", r.e2, 1.442792617355, 1.442792617355);
        check("join_line_line", "e3", r.e3, 1.066466326821, 1.442792617355);
        check(
            "join_line_line",
            "e4",
            r.e4,
            0.5819288371574,
            1.442792617355,
        );
    }
}

#[test]
fn join_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.7416409684458619,
            e0124: -1.494457740927146,
            e0134: 1.3738726184414287,
            e0234: -1.5692414326690731,
            e1234: 0.6007740469811953,
        };
        let r = lib::join_line_point(a0, a1);
        check("join_line_point", "e01", r.e01, 0.0, 1.0);
        check("join_line_point", "e02", r.e02, 0.0, 1.0);
        check("join_line_point", "e03", r.e03, 0.0, 1.0);
        check("join_line_point", "e04", r.e04, 0.0, 1.0);
        check("join_line_point", "e12", r.e12, 0.0, 1.0);
        check("join_line_point", "e13", r.e13, 0.0, 1.0);
        check("join_line_point", "e14", r.e14, 0.0, 1.0);
        check("join_line_point", "e23", r.e23, 0.0, 1.0);
        check("join_line_point", "e24", r.e24, 0.0, 1.0);
        check("join_line_point", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.8536770648913079,
            e013: -0.9904647714478046,
            e014: 1.190150085302836,
            e023: -1.9880102444522696,
            e024: 1.4855373060313959,
            e034: 0.6671113182391302,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.49906811068964047,
            e0124: -1.7155237668863235,
            e0134: 2.083412605616645,
            e0234: 0.17520695168453213,
            e1234: -0.6630118832593443,
        };
        let r = lib::join_line_point(a0, a1);
        check(
            "join_line_point",
            "e01",
            r.e01,
            -4.071693368312,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e02",
            r.e02,
            -4.301433276114,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e03",
            r.e03,
            3.635375304817,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e04",
            r.e04,
            -4.030909902605,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e12",
            r.e12,
            0.5659980384889,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e13",
            r.e13,
            0.6566899134196,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e14",
            r.e14,
            -0.7890836494179,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e23",
            r.e23,
            1.318074416113,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e24",
            r.e24,
            -0.9849288869239,
            4.301433276114,
        );
        check(
            "join_line_point",
            "e34",
            r.e34,
            -0.4423027314493,
            4.301433276114,
        );
    }
}

#[test]
fn join_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.47402331615316384,
            e0124: -0.47285046418943116,
            e0134: 0.06675275090159727,
            e0234: 1.2128577027441447,
        };
        let r = lib::join_line_direction(a0, a1);
        check("join_line_direction", "e01", r.e01, 0.0, 1.0);
        check("join_line_direction", "e02", r.e02, 0.0, 1.0);
        check("join_line_direction", "e03", r.e03, 0.0, 1.0);
        check("join_line_direction", "e04", r.e04, 0.0, 1.0);
        check("join_line_direction", "e12", r.e12, 0.0, 1.0);
        check("join_line_direction", "e13", r.e13, 0.0, 1.0);
        check("join_line_direction", "e14", r.e14, 0.0, 1.0);
        check("join_line_direction", "e23", r.e23, 0.0, 1.0);
        check("join_line_direction", "e24", r.e24, 0.0, 1.0);
        check("join_line_direction", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 1.114370001549056,
            e013: 0.06051414244736368,
            e014: 0.8528170943754728,
            e023: -0.32140169173110067,
            e024: 0.9693652614448516,
            e034: -0.08634322810083925,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.06786673674828804,
            e0124: 1.6590063575040015,
            e0134: -2.027759107122921,
            e0234: 1.0764973547802716,
        };
        let r = lib::join_line_direction(a0, a1);
        check(
            "join_line_direction",
            "e01",
            r.e01,
            -2.302189353146,
            2.740450618883,
        );
        check(
            "join_line_direction",
            "e02",
            r.e02,
            1.79861146582,
            2.740450618883,
        );
        check(
            "join_line_direction",
            "e03",
            r.e03,
            -0.5924417263126,
            2.740450618883,
        );
        check(
            "join_line_direction",
            "e04",
            r.e04,
            2.740450618883,
            2.740450618883,
        );
        check("join_line_direction", "e12", r.e12, 0.0, 2.740450618883);
        check("join_line_direction", "e13", r.e13, 0.0, 2.740450618883);
        check("join_line_direction", "e14", r.e14, 0.0, 2.740450618883);
        check("join_line_direction", "e23", r.e23, 0.0, 2.740450618883);
        check("join_line_direction", "e24", r.e24, 0.0, 2.740450618883);
        check("join_line_direction", "e34", r.e34, 0.0, 2.740450618883);
    }
}

#[test]
fn join_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.9662491478033592,
            e12: 0.08579819922139538,
            e13: -0.4564688584247321,
            e14: -0.6791446126975622,
            e23: 0.7556353672732561,
            e24: -0.9106087721870921,
            e34: 1.3661158004268683,
            e1234: 0.1810404611337735,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r.s, 0.0, 1.0);
        check("join_line_rotor", "e12", r.e12, 0.0, 1.0);
        check("join_line_rotor", "e13", r.e13, 0.0, 1.0);
        check("join_line_rotor", "e14", r.e14, 0.0, 1.0);
        check("join_line_rotor", "e23", r.e23, 0.0, 1.0);
        check("join_line_rotor", "e24", r.e24, 0.0, 1.0);
        check("join_line_rotor", "e34", r.e34, 0.0, 1.0);
        check("join_line_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.31102269122056725,
            e013: 0.28762938715216907,
            e014: -1.7930487083764837,
            e023: 0.90230629722539,
            e024: -2.26276022754777,
            e034: -1.047686162465766,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.5385984482762679,
            e12: -0.9884919070521585,
            e13: -1.3898547716704648,
            e14: -0.949356805786401,
            e23: 0.9696304491946317,
            e24: 1.8303219756120053,
            e34: -0.870626773272122,
            e1234: -1.4605293182977406,
        };
        let r = lib::join_line_rotor(a0, a1);
        check("join_line_rotor", "s", r.s, -5.501723125589, 5.501723125589);
        check(
            "join_line_rotor",
            "e12",
            r.e12,
            -0.4542577591835,
            5.501723125589,
        );
        check(
            "join_line_rotor",
            "e13",
            r.e13,
            -0.4200911527398,
            5.501723125589,
        );
        check(
            "join_line_rotor",
            "e14",
            r.e14,
            2.61880020772,
            5.501723125589,
        );
        check(
            "join_line_rotor",
            "e23",
            r.e23,
            -1.317844801182,
            5.501723125589,
        );
        check(
            "join_line_rotor",
            "e24",
            r.e24,
            3.304827652612,
            5.501723125589,
        );
        check(
            "join_line_rotor",
            "e34",
            r.e34,
            1.530176356656,
            5.501723125589,
        );
        check("join_line_rotor", "e1234", r.e1234, 0.0, 5.501723125589);
    }
}

#[test]
fn join_line_translator_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.7842218280843198,
            e01: 0.565711667283397,
            e02: 2.909921077945745,
            e03: 1.6795155513730549,
            e04: 1.819010269411412,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.8663590250889696,
            e013: 1.1756849967007807,
            e014: 0.3668226264453071,
            e023: -2.370373457460943,
            e024: -0.028986435283305145,
            e034: -0.5381680655371756,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.5794616997737558,
            e01: -0.0682530694728926,
            e02: -1.8136601725275292,
            e03: -0.4689954480446427,
            e04: -0.6245883454972756,
        };
        let r = lib::join_line_translator(a0, a1);
        check("join_line_translator", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.08191443085859997,
            e01: -0.6327071372224856,
            e02: -1.7568597608658727,
            e03: 1.2965914579900704,
            e04: 2.445285594173597,
            e12: -0.841624931788863,
            e13: 1.6491012371592302,
            e14: -0.3246492990050105,
            e23: -0.4652139673360045,
            e24: -1.2869739639302797,
            e34: -0.49806002577443276,
            e0123: -0.5769177267932739,
            e0124: 1.3958322454897312,
            e0134: 0.40718270783862043,
            e0234: 0.8187054030243137,
            e1234: -1.2538145680597246,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r.s, 0.0, 1.0);
        check("join_line_motor", "e01", r.e01, 0.0, 1.0);
        check("join_line_motor", "e02", r.e02, 0.0, 1.0);
        check("join_line_motor", "e03", r.e03, 0.0, 1.0);
        check("join_line_motor", "e04", r.e04, 0.0, 1.0);
        check("join_line_motor", "e12", r.e12, 0.0, 1.0);
        check("join_line_motor", "e13", r.e13, 0.0, 1.0);
        check("join_line_motor", "e14", r.e14, 0.0, 1.0);
        check("join_line_motor", "e23", r.e23, 0.0, 1.0);
        check("join_line_motor", "e24", r.e24, 0.0, 1.0);
        check("join_line_motor", "e34", r.e34, 0.0, 1.0);
        check("join_line_motor", "e0123", r.e0123, 0.0, 1.0);
        check("join_line_motor", "e0124", r.e0124, 0.0, 1.0);
        check("join_line_motor", "e0134", r.e0134, 0.0, 1.0);
        check("join_line_motor", "e0234", r.e0234, 0.0, 1.0);
        check("join_line_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 1.4696001009426756,
            e013: -1.9686701735328482,
            e014: -0.7416329906382736,
            e023: -0.6462426220347076,
            e024: 0.9703476828633334,
            e034: -0.005807569422161414,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.9009974308761571,
            e01: 0.90634770608808,
            e02: -1.4960791133545754,
            e03: -0.8977850239382286,
            e04: 1.344905275119247,
            e12: -0.5473683593677895,
            e13: 1.191981808956028,
            e14: -0.45039272486840387,
            e23: 0.7136296396555154,
            e24: -0.6331817380573562,
            e34: -0.6144783380768045,
            e0123: -1.4652639307197375,
            e0124: -0.7837376149309386,
            e0134: -0.687175064971801,
            e0234: 0.4975162648958546,
            e1234: -1.521783785472475,
        };
        let r = lib::join_line_motor(a0, a1);
        check("join_line_motor", "s", r.s, -3.541209644795, 3.541209644795);
        check(
            "join_line_motor",
            "e01",
            r.e01,
            -1.466105340224,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e02",
            r.e02,
            -1.197150158106,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e03",
            r.e03,
            -1.415017625333,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e04",
            r.e04,
            0.3023758671984,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e12",
            r.e12,
            -2.236413604743,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e13",
            r.e13,
            2.995890349026,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e14",
            r.e14,
            1.128605059925,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e23",
            r.e23,
            0.9834415436936,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e24",
            r.e24,
            -1.476659370052,
            3.541209644795,
        );
        check(
            "join_line_motor",
            "e34",
            r.e34,
            0.008837864979651,
            3.541209644795,
        );
        check("join_line_motor", "e0123", r.e0123, 0.0, 3.541209644795);
        check("join_line_motor", "e0124", r.e0124, 0.0, 3.541209644795);
        check("join_line_motor", "e0134", r.e0134, 0.0, 3.541209644795);
        check("join_line_motor", "e0234", r.e0234, 0.0, 3.541209644795);
        check("join_line_motor", "e1234", r.e1234, 0.0, 3.541209644795);
    }
}

#[test]
fn join_point_hyperplane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.08991783665344384,
            e1: 0.250170786601762,
            e2: 0.6886048299324473,
            e3: -1.2581303068873795,
            e4: 0.33533073087390197,
        };
        let r = lib::join_point_hyperplane(a0, a1);
        check("join_point_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.027122310131777672,
            e0124: 1.0142122907142195,
            e0134: 0.04769292136654458,
            e0234: 0.521652045143991,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.5180939372899793,
            e1: -0.7695922253236377,
            e2: -0.3456053099129648,
            e3: -2.3643658818947184,
            e4: -0.7217332717523165,
        };
        let r = lib::join_point_hyperplane(a0, a1);
        check(
            "join_point_hyperplane",
            "s",
            r,
            2.763370294932,
            2.763370294932,
        );
    }
}

#[test]
fn join_point_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -2.5002898886639304,
            e02: 1.0419733454174032,
            e03: 1.0756390266624523,
            e04: 0.47860071819487104,
            e12: 0.8801705372887662,
            e13: 0.14114872898378417,
            e14: -1.4636421431655697,
            e23: -0.41989347056952464,
            e24: 0.6575359261154533,
            e34: -0.3578025433677549,
        };
        let r = lib::join_point_plane(a0, a1);
        check("join_point_plane", "e0", r.e0, 0.0, 1.0);
        check("join_point_plane", "e1", r.e1, 0.0, 1.0);
        check("join_point_plane", "e2", r.e2, 0.0, 1.0);
        check("join_point_plane", "e3", r.e3, 0.0, 1.0);
        check("join_point_plane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.3014822986205541,
            e0124: -0.3453413271660532,
            e0134: -0.35579435132583737,
            e0234: -0.878018823890482,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.5595817144297685,
            e02: 1.3600915465176098,
            e03: 0.10091770805453594,
            e04: -0.30080208097575284,
            e12: 1.6648879816513091,
            e13: 0.7726305829102225,
            e14: 0.9960552470125517,
            e23: 0.6324538568949821,
            e24: 0.5862290311519027,
            e34: -0.7583779819864143,
        };
        let r = lib::join_point_plane(a0, a1);
        check(
            "join_point_plane",
            "e0",
            r.e0,
            -0.04842505833105,
            1.066652857418,
        );
        check(
            "join_point_plane",
            "e1",
            r.e1,
            -0.0252434431281,
            1.066652857418,
        );
        check(
            "join_point_plane",
            "e2",
            r.e2,
            -1.066652857418,
            1.066652857418,
        );
        check(
            "join_point_plane",
            "e3",
            r.e3,
            -0.6819982231837,
            1.066652857418,
        );
        check(
            "join_point_plane",
            "e4",
            r.e4,
            -0.4040790198521,
            1.066652857418,
        );
    }
}

#[test]
fn join_point_line_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.8755525919317263,
            e013: 2.3985026528055395,
            e014: -2.00653593936631,
            e023: -2.07439516996856,
            e024: -0.8987690382025093,
            e034: 0.44967048635760526,
            e123: 1.474612716381234,
            e124: -0.5735748543463695,
            e134: 0.08355165726816487,
            e234: 0.43898226132252455,
        };
        let r = lib::join_point_line(a0, a1);
        check("join_point_line", "e01", r.e01, 0.0, 1.0);
        check("join_point_line", "e02", r.e02, 0.0, 1.0);
        check("join_point_line", "e03", r.e03, 0.0, 1.0);
        check("join_point_line", "e04", r.e04, 0.0, 1.0);
        check("join_point_line", "e12", r.e12, 0.0, 1.0);
        check("join_point_line", "e13", r.e13, 0.0, 1.0);
        check("join_point_line", "e14", r.e14, 0.0, 1.0);
        check("join_point_line", "e23", r.e23, 0.0, 1.0);
        check("join_point_line", "e24", r.e24, 0.0, 1.0);
        check("join_point_line", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.33995406109318976,
            e0124: -0.17535497802102729,
            e0134: 0.5092595526712029,
            e0234: -0.6488786188729803,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.8089746356756677,
            e013: -0.5467171487494733,
            e014: -2.5496086944532976,
            e023: 1.2097463766043164,
            e024: -0.30733210597556465,
            e034: 0.42144094245984665,
            e123: -0.0735510448716754,
            e124: 0.6861865927548099,
            e134: -0.8030481242306396,
            e234: 0.22531702381197444,
        };
        let r = lib::join_point_line(a0, a1);
        check(
            "join_point_line",
            "e01",
            r.e01,
            1.182858317362,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e02",
            r.e02,
            -0.2083124974893,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e03",
            r.e03,
            -0.4045923901006,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e04",
            r.e04,
            1.736996611932,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e12",
            r.e12,
            -0.2461694607316,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e13",
            r.e13,
            0.3104560432953,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e14",
            r.e14,
            -0.208628591101,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e23",
            r.e23,
            -0.1243231376913,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e24",
            r.e24,
            0.4057413468376,
            1.736996611932,
        );
        check(
            "join_point_line",
            "e34",
            r.e34,
            -0.4063359109836,
            1.736996611932,
        );
    }
}

#[test]
fn join_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.20645289343265905,
            e0124: 0.8738680933164041,
            e0134: 1.494465913034698,
            e0234: 0.3312403254771767,
            e1234: 0.3815766927581172,
        };
        let r = lib::join_point_point(a0, a1);
        check("join_point_point", "e012", r.e012, 0.0, 1.0);
        check("join_point_point", "e013", r.e013, 0.0, 1.0);
        check("join_point_point", "e014", r.e014, 0.0, 1.0);
        check("join_point_point", "e023", r.e023, 0.0, 1.0);
        check("join_point_point", "e024", r.e024, 0.0, 1.0);
        check("join_point_point", "e034", r.e034, 0.0, 1.0);
        check("join_point_point", "e123", r.e123, 0.0, 1.0);
        check("join_point_point", "e124", r.e124, 0.0, 1.0);
        check("join_point_point", "e134", r.e134, 0.0, 1.0);
        check("join_point_point", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.595870776429054,
            e0124: -0.5147891761448499,
            e0134: -0.24707089677629354,
            e0234: -1.2781407583056212,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.91786443953973,
            e0124: 0.4439145907805495,
            e0134: 1.08428185321201,
            e0234: 0.8164987158571602,
            e1234: 1.5968032836692247,
        };
        let r = lib::join_point_point(a0, a1);
        check(
            "join_point_point",
            "e012",
            r.e012,
            -1.251811586665,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e013",
            r.e013,
            -1.119940356714,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e014",
            r.e014,
            -0.4484981858876,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e023",
            r.e023,
            -2.937828432852,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e024",
            r.e024,
            0.1470606304237,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e034",
            r.e034,
            1.184131760138,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e123",
            r.e123,
            -0.9514884124444,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e124",
            r.e124,
            -0.8220170468655,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e134",
            r.e134,
            -0.3945236192715,
            2.937828432852,
        );
        check(
            "join_point_point",
            "e234",
            r.e234,
            -2.040939359854,
            2.937828432852,
        );
    }
}

#[test]
fn join_point_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.9501225896494663,
            e0124: -0.8196687946627593,
            e0134: 2.0544202052679243,
            e0234: 0.292319432098915,
        };
        let r = lib::join_point_direction(a0, a1);
        check("join_point_direction", "e012", r.e012, 0.0, 1.0);
        check("join_point_direction", "e013", r.e013, 0.0, 1.0);
        check("join_point_direction", "e014", r.e014, 0.0, 1.0);
        check("join_point_direction", "e023", r.e023, 0.0, 1.0);
        check("join_point_direction", "e024", r.e024, 0.0, 1.0);
        check("join_point_direction", "e034", r.e034, 0.0, 1.0);
        check("join_point_direction", "e123", r.e123, 0.0, 1.0);
        check("join_point_direction", "e124", r.e124, 0.0, 1.0);
        check("join_point_direction", "e134", r.e134, 0.0, 1.0);
        check("join_point_direction", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.07478969764327147,
            e0124: 0.1234469165541499,
            e0134: 1.3549212959801706,
            e0234: 0.3319657900591233,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.7485677849384675,
            e0124: -0.08876982778903894,
            e0134: -0.7187029092987368,
            e0234: 0.5688306399995373,
        };
        let r = lib::join_point_direction(a0, a1);
        check(
            "join_point_direction",
            "e012",
            r.e012,
            0.09904745346261,
            1.06800200658,
        );
        check(
            "join_point_direction",
            "e013",
            r.e013,
            1.06800200658,
            1.06800200658,
        );
        check(
            "join_point_direction",
            "e014",
            r.e014,
            0.03155447204044,
            1.06800200658,
        );
        check(
            "join_point_direction",
            "e023",
            r.e023,
            0.2059562245641,
            1.06800200658,
        );
        check(
            "join_point_direction",
            "e024",
            r.e024,
            0.09968893456487,
            1.06800200658,
        );
        check(
            "join_point_direction",
            "e034",
            r.e034,
            1.009305527045,
            1.06800200658,
        );
        check("join_point_direction", "e123", r.e123, 0.0, 1.06800200658);
        check("join_point_direction", "e124", r.e124, 0.0, 1.06800200658);
        check("join_point_direction", "e134", r.e134, 0.0, 1.06800200658);
        check("join_point_direction", "e234", r.e234, 0.0, 1.06800200658);
    }
}

#[test]
fn join_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.47655339106715633,
            e12: 0.011320944088041312,
            e13: 0.11256601175958575,
            e14: -2.1327951485442913,
            e23: -0.5735266549454255,
            e24: 0.3266070696636291,
            e34: -0.6351238124775354,
            e1234: -0.1625704226145628,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_point_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_point_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_point_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_point_rotor", "e4", r.e4, 0.0, 1.0);
        check("join_point_rotor", "e012", r.e012, 0.0, 1.0);
        check("join_point_rotor", "e013", r.e013, 0.0, 1.0);
        check("join_point_rotor", "e014", r.e014, 0.0, 1.0);
        check("join_point_rotor", "e023", r.e023, 0.0, 1.0);
        check("join_point_rotor", "e024", r.e024, 0.0, 1.0);
        check("join_point_rotor", "e034", r.e034, 0.0, 1.0);
        check("join_point_rotor", "e123", r.e123, 0.0, 1.0);
        check("join_point_rotor", "e124", r.e124, 0.0, 1.0);
        check("join_point_rotor", "e134", r.e134, 0.0, 1.0);
        check("join_point_rotor", "e234", r.e234, 0.0, 1.0);
        check("join_point_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.34884538473446175,
            e0124: 2.9511988065742987,
            e0134: 2.058406795958829,
            e0234: 1.9338559233336123,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.5667690777182068,
            e12: 0.5737803931813801,
            e13: 0.2013184052471693,
            e14: -0.5326005306298841,
            e23: 0.5585449902687287,
            e24: 1.132559443733566,
            e34: 1.1672302235408116,
            e1234: -1.7370523162513916,
        };
        let r = lib::join_point_rotor(a0, a1);
        check("join_point_rotor", "e0", r.e0, 0.0, 5.126386722678);
        check(
            "join_point_rotor",
            "e1",
            r.e1,
            0.772738060423,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e2",
            r.e2,
            -0.9338568315365,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e3",
            r.e3,
            -1.167574889759,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e4",
            r.e4,
            0.08348769597335,
            5.126386722678,
        );
        check("join_point_rotor", "e012", r.e012, 0.0, 5.126386722678);
        check("join_point_rotor", "e013", r.e013, 0.0, 5.126386722678);
        check("join_point_rotor", "e014", r.e014, 0.0, 5.126386722678);
        check("join_point_rotor", "e023", r.e023, 0.0, 5.126386722678);
        check("join_point_rotor", "e024", r.e024, 0.0, 5.126386722678);
        check("join_point_rotor", "e034", r.e034, 0.0, 5.126386722678);
        check(
            "join_point_rotor",
            "e123",
            r.e123,
            0.6059626835666,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e124",
            r.e124,
            -5.126386722678,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e134",
            r.e134,
            -3.575560292708,
            5.126386722678,
        );
        check(
            "join_point_rotor",
            "e234",
            r.e234,
            -3.359208910923,
            5.126386722678,
        );
        check("join_point_rotor", "e01234", r.e01234, 0.0, 5.126386722678);
    }
}

#[test]
fn join_point_translator_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.4349193440617005,
            e01: 0.952937694699448,
            e02: 0.3774188284343855,
            e03: -1.0273622802397941,
            e04: -0.48971969247435976,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, 0.0, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
        check("join_point_translator", "e3", r.e3, 0.0, 1.0);
        check("join_point_translator", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.23197002201292913,
            e0124: 0.13879989314694538,
            e0134: -0.7196641672475539,
            e0234: -0.005771750799017301,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.8474378158763205,
            e01: 0.4500650794161335,
            e02: 0.46898445216146445,
            e03: -1.181780619484187,
            e04: 0.004291652505964767,
        };
        let r = lib::join_point_translator(a0, a1);
        check("join_point_translator", "e0", r.e0, -0.1718781527538, 1.0);
        check("join_point_translator", "e1", r.e1, 0.0, 1.0);
        check("join_point_translator", "e2", r.e2, 0.0, 1.0);
        check("join_point_translator", "e3", r.e3, 0.0, 1.0);
        check("join_point_translator", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.40937754397311005,
            e01: -0.6884266359157796,
            e02: 0.5250375787951623,
            e03: 0.31507929722602923,
            e04: -1.378871889781977,
            e12: -1.7489525058479105,
            e13: 0.5952678666480237,
            e14: 1.0268352865829473,
            e23: 0.631367841664773,
            e24: -0.5649224695722116,
            e34: 0.6388381300683014,
            e0123: -0.5282044559925172,
            e0124: -0.13000611325560776,
            e0134: -1.0681912421299795,
            e0234: 0.15973440700966343,
            e1234: -0.021674872118596696,
        };
        let r = lib::join_point_motor(a0, a1);
        check("join_point_motor", "e0", r.e0, 0.0, 1.0);
        check("join_point_motor", "e1", r.e1, 0.0, 1.0);
        check("join_point_motor", "e2", r.e2, 0.0, 1.0);
        check("join_point_motor", "e3", r.e3, 0.0, 1.0);
        check("join_point_motor", "e4", r.e4, 0.0, 1.0);
        check("join_point_motor", "e012", r.e012, 0.0, 1.0);
        check("join_point_motor", "e013", r.e013, 0.0, 1.0);
        check("join_point_motor", "e014", r.e014, 0.0, 1.0);
        check("join_point_motor", "e023", r.e023, 0.0, 1.0);
        check("join_point_motor", "e024", r.e024, 0.0, 1.0);
        check("join_point_motor", "e034", r.e034, 0.0, 1.0);
        check("join_point_motor", "e123", r.e123, 0.0, 1.0);
        check("join_point_motor", "e124", r.e124, 0.0, 1.0);
        check("join_point_motor", "e134", r.e134, 0.0, 1.0);
        check("join_point_motor", "e234", r.e234, 0.0, 1.0);
        check("join_point_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 1.0630615207029575,
            e0124: -1.6354800310684683,
            e0134: 0.6480633583409877,
            e0234: -1.7279913915146037,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.3002626565547277,
            e01: -0.8169823641211953,
            e02: 0.474232606661505,
            e03: -0.559420554540278,
            e04: 0.009568832873438578,
            e12: 1.5032213399395682,
            e13: -0.20118038094443777,
            e14: -0.2007031051190504,
            e23: 0.24700547258749003,
            e24: -0.3599497807654851,
            e34: -0.3135409141748784,
            e0123: -1.213549591716727,
            e0124: -0.6486412378949556,
            e0134: 0.4767053993863567,
            e0234: -1.5001549591519427,
            e1234: -0.7277869109849083,
        };
        let r = lib::join_point_motor(a0, a1);
        check(
            "join_point_motor",
            "e0",
            r.e0,
            -2.009154604407,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e1",
            r.e1,
            0.431796426076,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e2",
            r.e2,
            -2.576229778292,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e3",
            r.e3,
            -0.1457505107054,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e4",
            r.e4,
            1.092873405709,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e012",
            r.e012,
            -2.674281664711,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e013",
            r.e013,
            1.29322419072,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e014",
            r.e014,
            -0.3592815424102,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e023",
            r.e023,
            -3.691760259829,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e024",
            r.e024,
            1.332627003937,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e034",
            r.e034,
            -0.1484526344317,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e123",
            r.e123,
            -0.7736822603393,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e124",
            r.e124,
            1.190280959789,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e134",
            r.e134,
            -0.4716520296895,
            3.691760259829,
        );
        check(
            "join_point_motor",
            "e234",
            r.e234,
            1.257609517039,
            3.691760259829,
        );
        check("join_point_motor", "e01234", r.e01234, 0.0, 3.691760259829);
    }
}

#[test]
fn join_direction_hyperplane_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.6172066586287228,
            e1: -0.7178449750469234,
            e2: -0.6051034576391059,
            e3: -1.804277908448827,
            e4: 0.3434978967746431,
        };
        let r = lib::join_direction_hyperplane(a0, a1);
        check("join_direction_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.39245358005701525,
            e0124: 0.6381459840962825,
            e0134: 1.080080709974344,
            e0234: 0.6848288160543966,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::join_direction_hyperplane(a0, a1);
        check("join_direction_hyperplane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_direction_plane_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 1.5024635263145376,
            e02: -1.124233452098506,
            e03: 0.178054476355515,
            e04: 0.20099579923164837,
            e12: 0.28818220362967306,
            e13: 1.0072018464028016,
            e14: 0.08306075864715634,
            e23: -0.5916890018536194,
            e24: -0.1399965236403157,
            e34: 0.9563184932040929,
        };
        let r = lib::join_direction_plane(a0, a1);
        check("join_direction_plane", "e0", r.e0, 0.0, 1.0);
        check("join_direction_plane", "e1", r.e1, 0.0, 1.0);
        check("join_direction_plane", "e2", r.e2, 0.0, 1.0);
        check("join_direction_plane", "e3", r.e3, 0.0, 1.0);
        check("join_direction_plane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.3071060312230241,
            e0124: -0.4153235160863967,
            e0134: -0.8877086912871309,
            e0234: 1.7623890137538507,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::join_direction_plane(a0, a1);
        check("join_direction_plane", "e0", r.e0, 0.0, 1.0);
        check("join_direction_plane", "e1", r.e1, 0.0, 1.0);
        check("join_direction_plane", "e2", r.e2, 0.0, 1.0);
        check("join_direction_plane", "e3", r.e3, 0.0, 1.0);
        check("join_direction_plane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_direction_line_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.15580275166741991,
            e013: 1.1293673985745245,
            e014: 0.4806126817158518,
            e023: 0.9153855152630102,
            e024: -0.3727103623372693,
            e034: -0.4024753711709334,
            e123: -2.070712596190157,
            e124: -0.9281325008846267,
            e134: 1.489859093065565,
            e234: -0.1512028767100719,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "e01", r.e01, 0.0, 1.0);
        check("join_direction_line", "e02", r.e02, 0.0, 1.0);
        check("join_direction_line", "e03", r.e03, 0.0, 1.0);
        check("join_direction_line", "e04", r.e04, 0.0, 1.0);
        check("join_direction_line", "e12", r.e12, 0.0, 1.0);
        check("join_direction_line", "e13", r.e13, 0.0, 1.0);
        check("join_direction_line", "e14", r.e14, 0.0, 1.0);
        check("join_direction_line", "e23", r.e23, 0.0, 1.0);
        check("join_direction_line", "e24", r.e24, 0.0, 1.0);
        check("join_direction_line", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -1.9056031481457865,
            e0124: -1.0996586558410397,
            e0134: 0.262852954370319,
            e0234: -1.3055297912627257,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::join_direction_line(a0, a1);
        check("join_direction_line", "e01", r.e01, 0.0, 1.0);
        check("join_direction_line", "e02", r.e02, 0.0, 1.0);
        check("join_direction_line", "e03", r.e03, 0.0, 1.0);
        check("join_direction_line", "e04", r.e04, 0.0, 1.0);
        check("join_direction_line", "e12", r.e12, 0.0, 1.0);
        check("join_direction_line", "e13", r.e13, 0.0, 1.0);
        check("join_direction_line", "e14", r.e14, 0.0, 1.0);
        check("join_direction_line", "e23", r.e23, 0.0, 1.0);
        check("join_direction_line", "e24", r.e24, 0.0, 1.0);
        check("join_direction_line", "e34", r.e34, 0.0, 1.0);
    }
}

#[test]
fn join_direction_point_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.6761565862105889,
            e0124: 0.5044831940917968,
            e0134: 1.977816719778037,
            e0234: 0.16663719234845872,
            e1234: 1.1162647467140374,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e012", r.e012, 0.0, 1.0);
        check("join_direction_point", "e013", r.e013, 0.0, 1.0);
        check("join_direction_point", "e014", r.e014, 0.0, 1.0);
        check("join_direction_point", "e023", r.e023, 0.0, 1.0);
        check("join_direction_point", "e024", r.e024, 0.0, 1.0);
        check("join_direction_point", "e034", r.e034, 0.0, 1.0);
        check("join_direction_point", "e123", r.e123, 0.0, 1.0);
        check("join_direction_point", "e124", r.e124, 0.0, 1.0);
        check("join_direction_point", "e134", r.e134, 0.0, 1.0);
        check("join_direction_point", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 1.916227946008477,
            e0124: -1.4228821495956274,
            e0134: -0.8059399201795583,
            e0234: 0.16307841868899772,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_direction_point(a0, a1);
        check("join_direction_point", "e012", r.e012, 0.0, 1.0);
        check("join_direction_point", "e013", r.e013, 0.0, 1.0);
        check("join_direction_point", "e014", r.e014, 0.0, 1.0);
        check("join_direction_point", "e023", r.e023, 0.0, 1.0);
        check("join_direction_point", "e024", r.e024, 0.0, 1.0);
        check("join_direction_point", "e034", r.e034, 0.0, 1.0);
        check("join_direction_point", "e123", r.e123, 0.0, 1.0);
        check("join_direction_point", "e124", r.e124, 0.0, 1.0);
        check("join_direction_point", "e134", r.e134, 0.0, 1.0);
        check("join_direction_point", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn join_direction_direction_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.6908643527721974,
            e0124: 1.2154875349755303,
            e0134: -1.1635028598291743,
            e0234: 0.43710724302119586,
        };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "e012", r.e012, 0.0, 1.0);
        check("join_direction_direction", "e013", r.e013, 0.0, 1.0);
        check("join_direction_direction", "e014", r.e014, 0.0, 1.0);
        check("join_direction_direction", "e023", r.e023, 0.0, 1.0);
        check("join_direction_direction", "e024", r.e024, 0.0, 1.0);
        check("join_direction_direction", "e034", r.e034, 0.0, 1.0);
        check("join_direction_direction", "e123", r.e123, 0.0, 1.0);
        check("join_direction_direction", "e124", r.e124, 0.0, 1.0);
        check("join_direction_direction", "e134", r.e134, 0.0, 1.0);
        check("join_direction_direction", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 2.1797030857878883,
            e0124: 0.29553753000474736,
            e0134: -0.8005103150213265,
            e0234: 1.5647340522663622,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::join_direction_direction(a0, a1);
        check("join_direction_direction", "e012", r.e012, 0.0, 1.0);
        check("join_direction_direction", "e013", r.e013, 0.0, 1.0);
        check("join_direction_direction", "e014", r.e014, 0.0, 1.0);
        check("join_direction_direction", "e023", r.e023, 0.0, 1.0);
        check("join_direction_direction", "e024", r.e024, 0.0, 1.0);
        check("join_direction_direction", "e034", r.e034, 0.0, 1.0);
        check("join_direction_direction", "e123", r.e123, 0.0, 1.0);
        check("join_direction_direction", "e124", r.e124, 0.0, 1.0);
        check("join_direction_direction", "e134", r.e134, 0.0, 1.0);
        check("join_direction_direction", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn join_direction_rotor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.4202546955519966,
            e12: -2.523790094881501,
            e13: 1.8569250275062075,
            e14: 0.3435669758943028,
            e23: 0.3460639474234602,
            e24: 0.973086076326496,
            e34: -0.825740424353527,
            e1234: -0.018062267322463348,
        };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_rotor", "e4", r.e4, 0.0, 1.0);
        check("join_direction_rotor", "e012", r.e012, 0.0, 1.0);
        check("join_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_rotor", "e014", r.e014, 0.0, 1.0);
        check("join_direction_rotor", "e023", r.e023, 0.0, 1.0);
        check("join_direction_rotor", "e024", r.e024, 0.0, 1.0);
        check("join_direction_rotor", "e034", r.e034, 0.0, 1.0);
        check("join_direction_rotor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_rotor", "e124", r.e124, 0.0, 1.0);
        check("join_direction_rotor", "e134", r.e134, 0.0, 1.0);
        check("join_direction_rotor", "e234", r.e234, 0.0, 1.0);
        check("join_direction_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: 0.09116202875113351,
            e0124: -0.5598994502708262,
            e0134: -0.3327583016938094,
            e0234: 0.06917372931791411,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_direction_rotor(a0, a1);
        check("join_direction_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_rotor", "e4", r.e4, 0.0, 1.0);
        check("join_direction_rotor", "e012", r.e012, 0.0, 1.0);
        check("join_direction_rotor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_rotor", "e014", r.e014, 0.0, 1.0);
        check("join_direction_rotor", "e023", r.e023, 0.0, 1.0);
        check("join_direction_rotor", "e024", r.e024, 0.0, 1.0);
        check("join_direction_rotor", "e034", r.e034, 0.0, 1.0);
        check("join_direction_rotor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_rotor", "e124", r.e124, 0.0, 1.0);
        check("join_direction_rotor", "e134", r.e134, 0.0, 1.0);
        check("join_direction_rotor", "e234", r.e234, 0.0, 1.0);
        check("join_direction_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_direction_translator_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.24741234850544247,
            e01: 0.49079785422197836,
            e02: 0.07489368101623622,
            e03: 0.2690032717935875,
            e04: -0.6710685838174097,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
        check("join_direction_translator", "e3", r.e3, 0.0, 1.0);
        check("join_direction_translator", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.02079642048411065,
            e0124: 0.4197525120537918,
            e0134: 0.6067719577109809,
            e0234: 0.37754376158536357,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::join_direction_translator(a0, a1);
        check("join_direction_translator", "e0", r.e0, 0.0, 1.0);
        check("join_direction_translator", "e1", r.e1, 0.0, 1.0);
        check("join_direction_translator", "e2", r.e2, 0.0, 1.0);
        check("join_direction_translator", "e3", r.e3, 0.0, 1.0);
        check("join_direction_translator", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_direction_motor_matches_reference() {
    {
        let a0 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.13574068162523842,
            e01: -0.0616954700803493,
            e02: -2.1447948624827604,
            e03: -0.9324099109385611,
            e04: 1.9133942297621451,
            e12: 0.10630203434595724,
            e13: -0.33693599608361313,
            e14: -0.08002305873656634,
            e23: -1.4038464493328144,
            e24: -0.5166364157559354,
            e34: 1.4647783590599142,
            e0123: -0.9721313965982643,
            e0124: -0.05909102100909704,
            e0134: 0.27615448112777335,
            e0234: -0.6265585422597805,
            e1234: -0.03424510865006091,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_motor", "e4", r.e4, 0.0, 1.0);
        check("join_direction_motor", "e012", r.e012, 0.0, 1.0);
        check("join_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_motor", "e014", r.e014, 0.0, 1.0);
        check("join_direction_motor", "e023", r.e023, 0.0, 1.0);
        check("join_direction_motor", "e024", r.e024, 0.0, 1.0);
        check("join_direction_motor", "e034", r.e034, 0.0, 1.0);
        check("join_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_motor", "e124", r.e124, 0.0, 1.0);
        check("join_direction_motor", "e134", r.e134, 0.0, 1.0);
        check("join_direction_motor", "e234", r.e234, 0.0, 1.0);
        check("join_direction_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Direction {
            e0123: -0.5360884141641259,
            e0124: -0.4143452671696902,
            e0134: 1.4126304762655675,
            e0234: 1.134897879968172,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_direction_motor(a0, a1);
        check("join_direction_motor", "e0", r.e0, 0.0, 1.0);
        check("join_direction_motor", "e1", r.e1, 0.0, 1.0);
        check("join_direction_motor", "e2", r.e2, 0.0, 1.0);
        check("join_direction_motor", "e3", r.e3, 0.0, 1.0);
        check("join_direction_motor", "e4", r.e4, 0.0, 1.0);
        check("join_direction_motor", "e012", r.e012, 0.0, 1.0);
        check("join_direction_motor", "e013", r.e013, 0.0, 1.0);
        check("join_direction_motor", "e014", r.e014, 0.0, 1.0);
        check("join_direction_motor", "e023", r.e023, 0.0, 1.0);
        check("join_direction_motor", "e024", r.e024, 0.0, 1.0);
        check("join_direction_motor", "e034", r.e034, 0.0, 1.0);
        check("join_direction_motor", "e123", r.e123, 0.0, 1.0);
        check("join_direction_motor", "e124", r.e124, 0.0, 1.0);
        check("join_direction_motor", "e134", r.e134, 0.0, 1.0);
        check("join_direction_motor", "e234", r.e234, 0.0, 1.0);
        check("join_direction_motor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_hyperplane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.5830870899571527,
            e1: 1.2432680946468033,
            e2: -0.8023132303998342,
            e3: 0.9516830392200685,
            e4: 0.4528985834851676,
        };
        let r = lib::join_rotor_hyperplane(a0, a1);
        check("join_rotor_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 1.0133375896401933,
            e12: -0.1503249001915992,
            e13: -0.9375077341082636,
            e14: 1.9176641452403136,
            e23: -0.782088734082443,
            e24: -1.2416083706624288,
            e34: -0.28973657796682584,
            e1234: -0.760747422202693,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::join_rotor_hyperplane(a0, a1);
        check("join_rotor_hyperplane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.7010933492321971,
            e02: 0.1562150690817392,
            e03: -0.7461909918967291,
            e04: -0.9133148617887418,
            e12: 0.669252963584066,
            e13: 0.8514041218298851,
            e14: -0.5189351659378163,
            e23: 1.5254545554675847,
            e24: 1.0545759481887325,
            e34: 0.031116637031935884,
        };
        let r = lib::join_rotor_plane(a0, a1);
        check("join_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_plane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.597672109169609,
            e12: 1.698537678182075,
            e13: 0.10939195531858682,
            e14: 2.8879787645801205,
            e23: 0.3914068012168534,
            e24: 0.5214958860695804,
            e34: -1.133352443383173,
            e1234: 1.8868350147694262,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::join_rotor_plane(a0, a1);
        check("join_rotor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_plane", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_plane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.2913015096232212,
            e013: 0.39796266077890696,
            e014: -0.5850399571399324,
            e023: 1.1728360435448935,
            e024: 0.49769599814886023,
            e034: 1.4305178808281656,
            e123: 2.1430789623476256,
            e124: -1.4862972821217755,
            e134: 0.40033802195897855,
            e234: -0.9605529730387256,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r.s, 0.0, 1.0);
        check("join_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("join_rotor_line", "e13", r.e13, 0.0, 1.0);
        check("join_rotor_line", "e14", r.e14, 0.0, 1.0);
        check("join_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("join_rotor_line", "e24", r.e24, 0.0, 1.0);
        check("join_rotor_line", "e34", r.e34, 0.0, 1.0);
        check("join_rotor_line", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.0196082541620766,
            e12: 1.2934641900485222,
            e13: 0.4412577828746863,
            e14: -0.915316057453944,
            e23: -0.860264429883542,
            e24: -0.6577200328568468,
            e34: 0.419315941690128,
            e1234: -1.3318527665421904,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::join_rotor_line(a0, a1);
        check("join_rotor_line", "s", r.s, 0.0, 1.0);
        check("join_rotor_line", "e12", r.e12, 0.0, 1.0);
        check("join_rotor_line", "e13", r.e13, 0.0, 1.0);
        check("join_rotor_line", "e14", r.e14, 0.0, 1.0);
        check("join_rotor_line", "e23", r.e23, 0.0, 1.0);
        check("join_rotor_line", "e24", r.e24, 0.0, 1.0);
        check("join_rotor_line", "e34", r.e34, 0.0, 1.0);
        check("join_rotor_line", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.5464548979404761,
            e0124: -0.6155892932700683,
            e0134: -0.5425555886472802,
            e0234: -0.8513461805746674,
            e1234: 0.950008134149561,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_point", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_point", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_point", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_point", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_point", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_point", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_point", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_point", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_point", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_point", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1396036536229892,
            e12: 0.5799798204571356,
            e13: -0.695897392713629,
            e14: -0.38802154101436004,
            e23: -0.6926930768657964,
            e24: 2.07578395814759,
            e34: -0.8745080418097735,
            e1234: -1.077288271834917,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_rotor_point(a0, a1);
        check("join_rotor_point", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_point", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_point", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_point", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_point", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_point", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_point", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_point", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_point", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_point", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_point", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_point", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_point", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_point", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_point", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_point", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.32493448338110753,
            e0124: -0.9984916532857142,
            e0134: 1.3184359062318667,
            e0234: 1.7850700962541046,
        };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_direction", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_direction", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_direction", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_direction", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_direction", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_direction", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_direction", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_direction", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_direction", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_direction", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.23513471792866986,
            e12: -0.9984718111826351,
            e13: 0.5172173402503769,
            e14: -0.647147849985841,
            e23: -0.22336124848223374,
            e24: 0.6782106377887387,
            e34: 1.6975570027090294,
            e1234: 0.6961974724090223,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::join_rotor_direction(a0, a1);
        check("join_rotor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_direction", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_direction", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_direction", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_direction", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_direction", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_direction", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_direction", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_direction", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_direction", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_direction", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 1.0120444802740856,
            e01: 0.4007138528325125,
            e02: 0.8762693658567093,
            e03: 0.12190540670105057,
            e04: 0.11519346128605534,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_translator", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_translator", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_translator", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.6061709556518169,
            e12: 0.746113609286704,
            e13: -0.08780175794442355,
            e14: 0.456301334411597,
            e23: 0.3466520022284234,
            e24: -0.06973213006218587,
            e34: 0.43673517507208287,
            e1234: -0.48824773254798837,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::join_rotor_translator(a0, a1);
        check("join_rotor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_translator", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_translator", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_translator", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.6317640247683173,
            e01: 0.8857308627573259,
            e02: 2.229256924835515,
            e03: 1.7872328657231211,
            e04: 0.9413780039514659,
            e12: -0.03843982519155303,
            e13: -0.9509366745600586,
            e14: -0.7101406703065846,
            e23: -1.009219833970149,
            e24: -1.3279262525522013,
            e34: -0.7324757731644015,
            e0123: 1.7004154359292385,
            e0124: 0.18864786298661868,
            e0134: -0.4915580916754772,
            e0234: 0.6399017755913171,
            e1234: -0.5689708412400163,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_motor", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_motor", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_motor", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_motor", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_motor", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_motor", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_motor", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_motor", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_motor", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_motor", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_motor", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_motor", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_motor", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.1526895241621337,
            e12: -1.387870416717619,
            e13: -1.1169848421013402,
            e14: -1.2705098928067633,
            e23: -1.3187922326633619,
            e24: 1.305032801269177,
            e34: 1.2968999161112673,
            e1234: 0.22958217720988278,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_rotor_motor(a0, a1);
        check("join_rotor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_rotor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_rotor_motor", "e2", r.e2, 0.0, 1.0);
        check("join_rotor_motor", "e3", r.e3, 0.0, 1.0);
        check("join_rotor_motor", "e4", r.e4, 0.0, 1.0);
        check("join_rotor_motor", "e012", r.e012, 0.0, 1.0);
        check("join_rotor_motor", "e013", r.e013, 0.0, 1.0);
        check("join_rotor_motor", "e014", r.e014, 0.0, 1.0);
        check("join_rotor_motor", "e023", r.e023, 0.0, 1.0);
        check("join_rotor_motor", "e024", r.e024, 0.0, 1.0);
        check("join_rotor_motor", "e034", r.e034, 0.0, 1.0);
        check("join_rotor_motor", "e123", r.e123, 0.0, 1.0);
        check("join_rotor_motor", "e124", r.e124, 0.0, 1.0);
        check("join_rotor_motor", "e134", r.e134, 0.0, 1.0);
        check("join_rotor_motor", "e234", r.e234, 0.0, 1.0);
        check("join_rotor_motor", "e01234", r.e01234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.8992257288967492,
            e013: -1.574270213932731,
            e014: 0.09611820832689374,
            e023: 0.3018289224462599,
            e024: -1.241609728308376,
            e034: 0.8000918877291967,
            e123: 1.0707603768735752,
            e124: -0.7649951703066884,
            e134: -0.47837052306263794,
            e234: 0.8202522728868386,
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
            e04: 0.58152070777444,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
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
            e04: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.5482157661970015,
            e0124: -1.5421271475070122,
            e0134: 0.8878657220378706,
            e0234: -2.1689126887610035,
            e1234: -0.9300389416995376,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
        check("join_translator_point", "e3", r.e3, 0.0, 1.0);
        check("join_translator_point", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 2.678212981927465,
            e01: -0.6807853424156004,
            e02: -0.6406077537998575,
            e03: 2.552651559435344,
            e04: 0.09072264900348873,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_translator_point(a0, a1);
        check("join_translator_point", "e0", r.e0, 0.0, 1.0);
        check("join_translator_point", "e1", r.e1, 0.0, 1.0);
        check("join_translator_point", "e2", r.e2, 0.0, 1.0);
        check("join_translator_point", "e3", r.e3, 0.0, 1.0);
        check("join_translator_point", "e4", r.e4, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.6816270860852515,
            e0124: -0.9850512493940822,
            e0134: -1.753364610911009,
            e0234: -1.4789274935539813,
        };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
        check("join_translator_direction", "e3", r.e3, 0.0, 1.0);
        check("join_translator_direction", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7717349876463125,
            e01: 0.3852907809231748,
            e02: -0.11361809846339772,
            e03: -1.1487882509233123,
            e04: -1.5210837335919782,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::join_translator_direction(a0, a1);
        check("join_translator_direction", "e0", r.e0, 0.0, 1.0);
        check("join_translator_direction", "e1", r.e1, 0.0, 1.0);
        check("join_translator_direction", "e2", r.e2, 0.0, 1.0);
        check("join_translator_direction", "e3", r.e3, 0.0, 1.0);
        check("join_translator_direction", "e4", r.e4, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.2721156425162255,
            e12: 1.060590508197668,
            e13: -2.6914606910383805,
            e14: -0.6521258124652409,
            e23: -0.031074892302472464,
            e24: 0.964693880169869,
            e34: 1.0256701063673566,
            e1234: -0.06931380444596331,
        };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_translator_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_translator_rotor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.17647000453700445,
            e01: 0.7407653164250789,
            e02: -1.948006645403988,
            e03: -0.3509430135369723,
            e04: 0.2185364844027545,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_translator_rotor(a0, a1);
        check("join_translator_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_translator_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_translator_rotor", "e4", r.e4, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Motor {
            s: 1.010418401979866,
            e01: 0.015588309004218138,
            e02: 0.36463544550209015,
            e03: 0.7487191357890699,
            e04: -1.3580247237953775,
            e12: 0.21633307083787337,
            e13: -0.06761765785281794,
            e14: -0.009461677029806709,
            e23: -0.5662491801748929,
            e24: 0.49038305778825714,
            e34: -0.3711796735418263,
            e0123: 0.6648111201420553,
            e0124: 1.0750554675413284,
            e0134: -1.0287439808046444,
            e0234: -0.1660053040481084,
            e1234: -0.8150002434892566,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_motor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_motor", "e2", r.e2, 0.0, 1.0);
        check("join_translator_motor", "e3", r.e3, 0.0, 1.0);
        check("join_translator_motor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.25646547370047723,
            e01: 1.632746726197633,
            e02: -1.782379172383748,
            e03: 1.4580380295742963,
            e04: 0.18525182370726687,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_translator_motor(a0, a1);
        check("join_translator_motor", "e0", r.e0, 0.0, 1.0);
        check("join_translator_motor", "e1", r.e1, 0.0, 1.0);
        check("join_translator_motor", "e2", r.e2, 0.0, 1.0);
        check("join_translator_motor", "e3", r.e3, 0.0, 1.0);
        check("join_translator_motor", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_motor_hyperplane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.2479658725123024,
            e1: 0.8650858720914258,
            e2: 1.0163454564490089,
            e3: 0.37849832416489276,
            e4: -0.01554859162830758,
        };
        let r = lib::join_motor_hyperplane(a0, a1);
        check("join_motor_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.22158090438892536,
            e01: -0.6597567997400788,
            e02: 0.9685475189944159,
            e03: 0.3496692198600212,
            e04: 1.3315870249985569,
            e12: 1.6441846669699816,
            e13: 0.7265270395358158,
            e14: -1.437452298491685,
            e23: 1.7421710327886522,
            e24: -1.2536064659477792,
            e34: 0.4952587787819935,
            e0123: 1.0883718194287888,
            e0124: 0.37563994983811033,
            e0134: -0.42245784855219454,
            e0234: 0.4199566451285732,
            e1234: 1.1802097887228127,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::join_motor_hyperplane(a0, a1);
        check("join_motor_hyperplane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn join_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.5399338059227029,
            e02: -0.9993544059061006,
            e03: 1.1857439061116912,
            e04: 0.8004307860226422,
            e12: -1.2653186172527884,
            e13: 1.7282730869426435,
            e14: -1.5106395814315043,
            e23: -0.7500799259973862,
            e24: -1.2435387730483047,
            e34: -1.5029583945698677,
        };
        let r = lib::join_motor_plane(a0, a1);
        check("join_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("join_motor_plane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.6516633746947371,
            e01: 0.5543862424482789,
            e02: -0.5324977938659256,
            e03: -1.146990037884952,
            e04: -0.5295510026161339,
            e12: -0.7304706097817327,
            e13: 1.1899201251759297,
            e14: -0.4509144221908304,
            e23: -2.426370562496912,
            e24: 0.22450082315568065,
            e34: 2.367470000013871,
            e0123: 0.38977365838871897,
            e0124: -0.46620820908019306,
            e0134: 1.9613618393137435,
            e0234: 1.0180818610556406,
            e1234: 1.1282534204398795,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::join_motor_plane(a0, a1);
        check("join_motor_plane", "e0", r.e0, 0.0, 1.0);
        check("join_motor_plane", "e1", r.e1, 0.0, 1.0);
        check("join_motor_plane", "e2", r.e2, 0.0, 1.0);
        check("join_motor_plane", "e3", r.e3, 0.0, 1.0);
        check("join_motor_plane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.208358569878604,
            e013: -1.2943706487874682,
            e014: -1.760804302617531,
            e023: -1.2397555309404942,
            e024: 0.3783687365083613,
            e034: -1.3423146323805832,
            e123: 1.033924295864992,
            e124: 1.6154983535826217,
            e134: -0.4832805740175863,
            e234: 0.1996637593916909,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r.s, 0.0, 1.0);
        check("join_motor_line", "e01", r.e01, 0.0, 1.0);
        check("join_motor_line", "e02", r.e02, 0.0, 1.0);
        check("join_motor_line", "e03", r.e03, 0.0, 1.0);
        check("join_motor_line", "e04", r.e04, 0.0, 1.0);
        check("join_motor_line", "e12", r.e12, 0.0, 1.0);
        check("join_motor_line", "e13", r.e13, 0.0, 1.0);
        check("join_motor_line", "e14", r.e14, 0.0, 1.0);
        check("join_motor_line", "e23", r.e23, 0.0, 1.0);
        check("join_motor_line", "e24", r.e24, 0.0, 1.0);
        check("join_motor_line", "e34", r.e34, 0.0, 1.0);
        check("join_motor_line", "e0123", r.e0123, 0.0, 1.0);
        check("join_motor_line", "e0124", r.e0124, 0.0, 1.0);
        check("join_motor_line", "e0134", r.e0134, 0.0, 1.0);
        check("join_motor_line", "e0234", r.e0234, 0.0, 1.0);
        check("join_motor_line", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.4296186400751898,
            e01: 3.5559877372939988,
            e02: -0.9939959212777794,
            e03: 1.0842517361317585,
            e04: 0.4626741402941363,
            e12: -1.4576950044737225,
            e13: -0.06283225544229769,
            e14: -0.09097437680836248,
            e23: 1.571888884479058,
            e24: -0.7454928954972905,
            e34: 0.8857484955393703,
            e0123: 1.217428710622277,
            e0124: 1.7864687619586712,
            e0134: 0.8077239371365771,
            e0234: -1.2317528854080435,
            e1234: 2.189774820437396,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::join_motor_line(a0, a1);
        check("join_motor_line", "s", r.s, 0.0, 1.0);
        check("join_motor_line", "e01", r.e01, 0.0, 1.0);
        check("join_motor_line", "e02", r.e02, 0.0, 1.0);
        check("join_motor_line", "e03", r.e03, 0.0, 1.0);
        check("join_motor_line", "e04", r.e04, 0.0, 1.0);
        check("join_motor_line", "e12", r.e12, 0.0, 1.0);
        check("join_motor_line", "e13", r.e13, 0.0, 1.0);
        check("join_motor_line", "e14", r.e14, 0.0, 1.0);
        check("join_motor_line", "e23", r.e23, 0.0, 1.0);
        check("join_motor_line", "e24", r.e24, 0.0, 1.0);
        check("join_motor_line", "e34", r.e34, 0.0, 1.0);
        check("join_motor_line", "e0123", r.e0123, 0.0, 1.0);
        check("join_motor_line", "e0124", r.e0124, 0.0, 1.0);
        check("join_motor_line", "e0134", r.e0134, 0.0, 1.0);
        check("join_motor_line", "e0234", r.e0234, 0.0, 1.0);
        check("join_motor_line", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn join_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.09719296228320522,
            e0124: -0.35544525408251615,
            e0134: 0.4240480891025225,
            e0234: 1.5168057871935772,
            e1234: 0.5002074950866203,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
        check("join_motor_point", "e3", r.e3, 0.0, 1.0);
        check("join_motor_point", "e4", r.e4, 0.0, 1.0);
        check("join_motor_point", "e012", r.e012, 0.0, 1.0);
        check("join_motor_point", "e013", r.e013, 0.0, 1.0);
        check("join_motor_point", "e014", r.e014, 0.0, 1.0);
        check("join_motor_point", "e023", r.e023, 0.0, 1.0);
        check("join_motor_point", "e024", r.e024, 0.0, 1.0);
        check("join_motor_point", "e034", r.e034, 0.0, 1.0);
        check("join_motor_point", "e123", r.e123, 0.0, 1.0);
        check("join_motor_point", "e124", r.e124, 0.0, 1.0);
        check("join_motor_point", "e134", r.e134, 0.0, 1.0);
        check("join_motor_point", "e234", r.e234, 0.0, 1.0);
        check("join_motor_point", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.39754144183698986,
            e01: -0.894983210804852,
            e02: 1.4112047614330356,
            e03: -2.125034339422745,
            e04: 1.1811334107572986,
            e12: 2.021526212630443,
            e13: -0.02787641899793503,
            e14: -0.4819617587316509,
            e23: -0.0279727637390331,
            e24: 0.3105764575217108,
            e34: 0.18743197084897403,
            e0123: 1.4493929557432337,
            e0124: 0.8479135263808273,
            e0134: 0.47256055934916147,
            e0234: 1.0719211027042566,
            e1234: 0.822725368670993,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_motor_point(a0, a1);
        check("join_motor_point", "e0", r.e0, 0.0, 1.0);
        check("join_motor_point", "e1", r.e1, 0.0, 1.0);
        check("join_motor_point", "e2", r.e2, 0.0, 1.0);
        check("join_motor_point", "e3", r.e3, 0.0, 1.0);
        check("join_motor_point", "e4", r.e4, 0.0, 1.0);
        check("join_motor_point", "e012", r.e012, 0.0, 1.0);
        check("join_motor_point", "e013", r.e013, 0.0, 1.0);
        check("join_motor_point", "e014", r.e014, 0.0, 1.0);
        check("join_motor_point", "e023", r.e023, 0.0, 1.0);
        check("join_motor_point", "e024", r.e024, 0.0, 1.0);
        check("join_motor_point", "e034", r.e034, 0.0, 1.0);
        check("join_motor_point", "e123", r.e123, 0.0, 1.0);
        check("join_motor_point", "e124", r.e124, 0.0, 1.0);
        check("join_motor_point", "e134", r.e134, 0.0, 1.0);
        check("join_motor_point", "e234", r.e234, 0.0, 1.0);
        check("join_motor_point", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.9648609709222423,
            e0124: 0.11666001709087748,
            e0134: -0.5937045721816676,
            e0234: 0.0033814119494193907,
        };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_motor_direction", "e4", r.e4, 0.0, 1.0);
        check("join_motor_direction", "e012", r.e012, 0.0, 1.0);
        check("join_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_motor_direction", "e014", r.e014, 0.0, 1.0);
        check("join_motor_direction", "e023", r.e023, 0.0, 1.0);
        check("join_motor_direction", "e024", r.e024, 0.0, 1.0);
        check("join_motor_direction", "e034", r.e034, 0.0, 1.0);
        check("join_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_motor_direction", "e124", r.e124, 0.0, 1.0);
        check("join_motor_direction", "e134", r.e134, 0.0, 1.0);
        check("join_motor_direction", "e234", r.e234, 0.0, 1.0);
        check("join_motor_direction", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2.0390991694026175,
            e01: 0.508630986412718,
            e02: 0.4484412439187771,
            e03: -1.384193670395036,
            e04: -0.8807344364041595,
            e12: 1.0992723810788494,
            e13: 0.34403509523618997,
            e14: 1.4045445474705893,
            e23: -1.1228500019547563,
            e24: -0.7231020426010596,
            e34: 0.040073351844057144,
            e0123: 0.6468642001618293,
            e0124: 0.7099209032517256,
            e0134: -0.6842281668781278,
            e0234: -2.2470334174693742,
            e1234: 0.8104836680781493,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::join_motor_direction(a0, a1);
        check("join_motor_direction", "e0", r.e0, 0.0, 1.0);
        check("join_motor_direction", "e1", r.e1, 0.0, 1.0);
        check("join_motor_direction", "e2", r.e2, 0.0, 1.0);
        check("join_motor_direction", "e3", r.e3, 0.0, 1.0);
        check("join_motor_direction", "e4", r.e4, 0.0, 1.0);
        check("join_motor_direction", "e012", r.e012, 0.0, 1.0);
        check("join_motor_direction", "e013", r.e013, 0.0, 1.0);
        check("join_motor_direction", "e014", r.e014, 0.0, 1.0);
        check("join_motor_direction", "e023", r.e023, 0.0, 1.0);
        check("join_motor_direction", "e024", r.e024, 0.0, 1.0);
        check("join_motor_direction", "e034", r.e034, 0.0, 1.0);
        check("join_motor_direction", "e123", r.e123, 0.0, 1.0);
        check("join_motor_direction", "e124", r.e124, 0.0, 1.0);
        check("join_motor_direction", "e134", r.e134, 0.0, 1.0);
        check("join_motor_direction", "e234", r.e234, 0.0, 1.0);
        check("join_motor_direction", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.73402050507076,
            e12: 1.110345583451531,
            e13: -0.00528648899971061,
            e14: -1.0089961930612632,
            e23: 0.12418317246903228,
            e24: 0.2734679426230523,
            e34: 0.5953899006735608,
            e1234: 2.1749267530155643,
        };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_motor_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_motor_rotor", "e4", r.e4, 0.0, 1.0);
        check("join_motor_rotor", "e012", r.e012, 0.0, 1.0);
        check("join_motor_rotor", "e013", r.e013, 0.0, 1.0);
        check("join_motor_rotor", "e014", r.e014, 0.0, 1.0);
        check("join_motor_rotor", "e023", r.e023, 0.0, 1.0);
        check("join_motor_rotor", "e024", r.e024, 0.0, 1.0);
        check("join_motor_rotor", "e034", r.e034, 0.0, 1.0);
        check("join_motor_rotor", "e123", r.e123, 0.0, 1.0);
        check("join_motor_rotor", "e124", r.e124, 0.0, 1.0);
        check("join_motor_rotor", "e134", r.e134, 0.0, 1.0);
        check("join_motor_rotor", "e234", r.e234, 0.0, 1.0);
        check("join_motor_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.4265002231998973,
            e01: 0.6013741621017237,
            e02: 2.0423247579088684,
            e03: -1.16359000042065,
            e04: -0.2962848560286689,
            e12: -0.10300874891201223,
            e13: 0.60099640465839,
            e14: 0.03270068492378021,
            e23: -1.215042880822852,
            e24: -0.18956499677770694,
            e34: 0.5431216257289457,
            e0123: -0.31542503600949223,
            e0124: -0.012236348891216173,
            e0134: -0.6723053550143848,
            e0234: 0.4623600283716273,
            e1234: 0.355021276269242,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_motor_rotor(a0, a1);
        check("join_motor_rotor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_rotor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_rotor", "e2", r.e2, 0.0, 1.0);
        check("join_motor_rotor", "e3", r.e3, 0.0, 1.0);
        check("join_motor_rotor", "e4", r.e4, 0.0, 1.0);
        check("join_motor_rotor", "e012", r.e012, 0.0, 1.0);
        check("join_motor_rotor", "e013", r.e013, 0.0, 1.0);
        check("join_motor_rotor", "e014", r.e014, 0.0, 1.0);
        check("join_motor_rotor", "e023", r.e023, 0.0, 1.0);
        check("join_motor_rotor", "e024", r.e024, 0.0, 1.0);
        check("join_motor_rotor", "e034", r.e034, 0.0, 1.0);
        check("join_motor_rotor", "e123", r.e123, 0.0, 1.0);
        check("join_motor_rotor", "e124", r.e124, 0.0, 1.0);
        check("join_motor_rotor", "e134", r.e134, 0.0, 1.0);
        check("join_motor_rotor", "e234", r.e234, 0.0, 1.0);
        check("join_motor_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn join_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.137130600798704,
            e01: -0.5837082995578758,
            e02: 1.1757126745248085,
            e03: 0.4912787543527875,
            e04: 1.2249846771848867,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_motor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_motor_translator", "e2", r.e2, 0.0, 1.0);
        check("join_motor_translator", "e3", r.e3, 0.0, 1.0);
        check("join_motor_translator", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.24182524609636583,
            e01: 0.7991497318618174,
            e02: 1.242201194065527,
            e03: 0.2109640754542439,
            e04: -0.7833661242648206,
            e12: 1.1437577218088855,
            e13: -0.5467577155876738,
            e14: 0.9297353628717745,
            e23: -0.6599046925692623,
            e24: -0.056615290392810734,
            e34: 0.5555166130952766,
            e0123: -1.3541965587047564,
            e0124: 0.49803170032220356,
            e0134: 1.1610193095360641,
            e0234: 1.4799750432680212,
            e1234: -0.23445318113285035,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::join_motor_translator(a0, a1);
        check("join_motor_translator", "e0", r.e0, 0.0, 1.0);
        check("join_motor_translator", "e1", r.e1, 0.0, 1.0);
        check("join_motor_translator", "e2", r.e2, 0.0, 1.0);
        check("join_motor_translator", "e3", r.e3, 0.0, 1.0);
        check("join_motor_translator", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn join_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.27327517928722483,
            e01: 0.19113989731885098,
            e02: 0.043232510578232644,
            e03: -2.6241487014334814,
            e04: -0.18130307728786127,
            e12: -0.5959605155642009,
            e13: 0.09765334645359132,
            e14: 0.6553735382605852,
            e23: 0.0012567029567007238,
            e24: -1.2066476350301114,
            e34: 0.8884211604795617,
            e0123: 0.8304540383587158,
            e0124: 0.5172224437382137,
            e0134: -0.546286192893386,
            e0234: 0.049868486928409714,
            e1234: -1.5067455815574011,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_motor", "e2", r.e2, 0.0, 1.0);
        check("join_motor_motor", "e3", r.e3, 0.0, 1.0);
        check("join_motor_motor", "e4", r.e4, 0.0, 1.0);
        check("join_motor_motor", "e012", r.e012, 0.0, 1.0);
        check("join_motor_motor", "e013", r.e013, 0.0, 1.0);
        check("join_motor_motor", "e014", r.e014, 0.0, 1.0);
        check("join_motor_motor", "e023", r.e023, 0.0, 1.0);
        check("join_motor_motor", "e024", r.e024, 0.0, 1.0);
        check("join_motor_motor", "e034", r.e034, 0.0, 1.0);
        check("join_motor_motor", "e123", r.e123, 0.0, 1.0);
        check("join_motor_motor", "e124", r.e124, 0.0, 1.0);
        check("join_motor_motor", "e134", r.e134, 0.0, 1.0);
        check("join_motor_motor", "e234", r.e234, 0.0, 1.0);
        check("join_motor_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5794421218086285,
            e01: 0.7709006634139434,
            e02: 1.0453516344930724,
            e03: 1.144000199779164,
            e04: 1.0497083189579433,
            e12: -0.05697862192783498,
            e13: 2.1548950182028466,
            e14: 0.10277310826458791,
            e23: -0.5375884951560178,
            e24: -0.18482871064698164,
            e34: 0.4448157037181648,
            e0123: -1.6113902339694814,
            e0124: -0.6032375336875048,
            e0134: -1.1693697305168942,
            e0234: 0.6414193720790562,
            e1234: 0.3405346877728951,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::join_motor_motor(a0, a1);
        check("join_motor_motor", "e0", r.e0, 0.0, 1.0);
        check("join_motor_motor", "e1", r.e1, 0.0, 1.0);
        check("join_motor_motor", "e2", r.e2, 0.0, 1.0);
        check("join_motor_motor", "e3", r.e3, 0.0, 1.0);
        check("join_motor_motor", "e4", r.e4, 0.0, 1.0);
        check("join_motor_motor", "e012", r.e012, 0.0, 1.0);
        check("join_motor_motor", "e013", r.e013, 0.0, 1.0);
        check("join_motor_motor", "e014", r.e014, 0.0, 1.0);
        check("join_motor_motor", "e023", r.e023, 0.0, 1.0);
        check("join_motor_motor", "e024", r.e024, 0.0, 1.0);
        check("join_motor_motor", "e034", r.e034, 0.0, 1.0);
        check("join_motor_motor", "e123", r.e123, 0.0, 1.0);
        check("join_motor_motor", "e124", r.e124, 0.0, 1.0);
        check("join_motor_motor", "e134", r.e134, 0.0, 1.0);
        check("join_motor_motor", "e234", r.e234, 0.0, 1.0);
        check("join_motor_motor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.29024512388078233,
            e1: 2.2046013427535662,
            e2: -0.5704849677628053,
            e3: 0.642274592059216,
            e4: -0.39532246943189975,
        };
        let r = lib::lc_hyperplane_hyperplane(a0, a1);
        check("lc_hyperplane_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -1.0109141377147184,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.04794666049869519,
            e1: -0.6326187087795687,
            e2: -0.20581695649887333,
            e3: 1.287510070024975,
            e4: 1.2549567028686655,
        };
        let r = lib::lc_hyperplane_hyperplane(a0, a1);
        check("lc_hyperplane_hyperplane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_plane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: 1.5317396684798155,
            e02: 0.497403381726108,
            e03: 1.073996848935142,
            e04: -0.37650164749059234,
            e12: 0.536251944553585,
            e13: -0.8608099043985661,
            e14: -0.20043733047787834,
            e23: -0.6277895260505485,
            e24: -0.806225163853542,
            e34: 1.0822842982336691,
        };
        let r = lib::lc_hyperplane_plane(a0, a1);
        check("lc_hyperplane_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_plane", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_plane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.09497892605877567,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.7696023694320472,
            e02: -0.172989883232168,
            e03: 0.039128086371983874,
            e04: 0.972878774131671,
            e12: 0.9633131501082594,
            e13: -0.5982309342305328,
            e14: -1.4491224354376868,
            e23: -0.31280746582865204,
            e24: 0.3627495293750492,
            e34: -0.7441575419087788,
        };
        let r = lib::lc_hyperplane_plane(a0, a1);
        check("lc_hyperplane_plane", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_plane", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_plane", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_plane", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_plane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_line_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.11592379762595888,
            e013: -0.3914161824357257,
            e014: 0.24237534022219923,
            e023: 0.30801698720065035,
            e024: 0.9818953255911302,
            e034: 0.8414383381514944,
            e123: -0.6772147957094908,
            e124: -2.077709592065462,
            e134: 0.02216317103677878,
            e234: -1.7102419211758153,
        };
        let r = lib::lc_hyperplane_line(a0, a1);
        check("lc_hyperplane_line", "e01", r.e01, 0.0, 1.0);
        check("lc_hyperplane_line", "e02", r.e02, 0.0, 1.0);
        check("lc_hyperplane_line", "e03", r.e03, 0.0, 1.0);
        check("lc_hyperplane_line", "e04", r.e04, 0.0, 1.0);
        check("lc_hyperplane_line", "e12", r.e12, 0.0, 1.0);
        check("lc_hyperplane_line", "e13", r.e13, 0.0, 1.0);
        check("lc_hyperplane_line", "e14", r.e14, 0.0, 1.0);
        check("lc_hyperplane_line", "e23", r.e23, 0.0, 1.0);
        check("lc_hyperplane_line", "e24", r.e24, 0.0, 1.0);
        check("lc_hyperplane_line", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.2610091965850196,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.14683339677660492,
            e013: 0.9880368861065344,
            e014: 0.2091411515301079,
            e023: -0.42924920414983725,
            e024: 0.7302233153106747,
            e034: -0.17352608646703233,
            e123: 0.368188823820217,
            e124: -0.8464671103785619,
            e134: 0.8882613498694873,
            e234: -1.0308505965752826,
        };
        let r = lib::lc_hyperplane_line(a0, a1);
        check("lc_hyperplane_line", "e01", r.e01, 0.0, 1.0);
        check("lc_hyperplane_line", "e02", r.e02, 0.0, 1.0);
        check("lc_hyperplane_line", "e03", r.e03, 0.0, 1.0);
        check("lc_hyperplane_line", "e04", r.e04, 0.0, 1.0);
        check("lc_hyperplane_line", "e12", r.e12, 0.0, 1.0);
        check("lc_hyperplane_line", "e13", r.e13, 0.0, 1.0);
        check("lc_hyperplane_line", "e14", r.e14, 0.0, 1.0);
        check("lc_hyperplane_line", "e23", r.e23, 0.0, 1.0);
        check("lc_hyperplane_line", "e24", r.e24, 0.0, 1.0);
        check("lc_hyperplane_line", "e34", r.e34, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_point_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.3576871033863998,
            e0124: -3.0083153433257563,
            e0134: 1.1432106009113068,
            e0234: 0.3500153329772752,
            e1234: -1.4122260786716339,
        };
        let r = lib::lc_hyperplane_point(a0, a1);
        check("lc_hyperplane_point", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_point", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_point", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_point", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_point", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_point", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_point", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_point", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_point", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_point", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -2.968472045892327,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.6168649862733434,
            e0124: 0.6355935324251952,
            e0134: 0.2083245231799722,
            e0234: -0.03864267117545565,
            e1234: 0.06456305693814787,
        };
        let r = lib::lc_hyperplane_point(a0, a1);
        check("lc_hyperplane_point", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_point", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_point", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_point", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_point", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_point", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_point", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_point", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_point", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_point", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_direction_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.6146866033884562,
            e0124: -0.03133330083709716,
            e0134: -1.4093755066810854,
            e0234: 0.491332793088411,
        };
        let r = lib::lc_hyperplane_direction(a0, a1);
        check("lc_hyperplane_direction", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_direction", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_direction", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_direction", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_direction", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_direction", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_direction", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_direction", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.8735566656822998,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 1.2372051138240079,
            e0124: -1.261869467346085,
            e0134: -1.277941264452391,
            e0234: -1.835960592586293,
        };
        let r = lib::lc_hyperplane_direction(a0, a1);
        check("lc_hyperplane_direction", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_direction", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_direction", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_direction", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_direction", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_direction", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_direction", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_direction", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_direction", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_direction", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_rotor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.31114035928388245,
            e12: 0.3933629066376413,
            e13: 0.5030283819612391,
            e14: -2.0736518004049866,
            e23: 0.5717612389176479,
            e24: 1.1194037704036919,
            e34: -0.30259708071445174,
            e1234: 0.9304309788508534,
        };
        let r = lib::lc_hyperplane_rotor(a0, a1);
        check("lc_hyperplane_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.5585780740102104,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.11219437016232113,
            e12: -1.070360386094782,
            e13: 0.12294856026488651,
            e14: 0.5242541681917267,
            e23: 0.35528314103785624,
            e24: 0.18475786908644964,
            e34: -0.06105504417667586,
            e1234: 1.6865964087224816,
        };
        let r = lib::lc_hyperplane_rotor(a0, a1);
        check("lc_hyperplane_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e4", r.e4, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e234", r.e234, 0.0, 1.0);
        check("lc_hyperplane_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_translator_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.25405465721543286,
            e01: 1.3167785476315477,
            e02: 0.5928492385318229,
            e03: 0.6781606737789809,
            e04: -1.6674170094998662,
        };
        let r = lib::lc_hyperplane_translator(a0, a1);
        check("lc_hyperplane_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_translator", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_translator", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_translator", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.3884341234143758,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Translator {
            s: -1.23345651710178,
            e01: -1.9324669025540562,
            e02: -0.6669255756118767,
            e03: -1.8449328554271474,
            e04: 1.1969078212682367,
        };
        let r = lib::lc_hyperplane_translator(a0, a1);
        check("lc_hyperplane_translator", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_translator", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_translator", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_translator", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_translator", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_hyperplane_motor_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.9029779215716114,
            e01: 0.815054468194417,
            e02: 0.9741955152429161,
            e03: -0.2805481135473479,
            e04: -1.1989329042119992,
            e12: -0.2887916155504754,
            e13: 2.4196814158042086,
            e14: -0.5572777139729976,
            e23: 0.07882722993799952,
            e24: -0.40623434249899504,
            e34: 0.216310604451287,
            e0123: 0.6053175967592979,
            e0124: 2.071022616508538,
            e0134: 0.9013663574332037,
            e0234: -1.0069588116416313,
            e1234: 0.6436748685027279,
        };
        let r = lib::lc_hyperplane_motor(a0, a1);
        check("lc_hyperplane_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_motor", "e4", r.e4, 0.0, 1.0);
        check("lc_hyperplane_motor", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_motor", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_motor", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_motor", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_motor", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_motor", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_motor", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_motor", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_motor", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_motor", "e234", r.e234, 0.0, 1.0);
        check("lc_hyperplane_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.7015188091881432,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.9641658849820524,
            e01: -1.456984517768005,
            e02: -1.644471962189722,
            e03: -0.7971548596702873,
            e04: -0.15499263521056153,
            e12: 0.03477010972453624,
            e13: 0.6679814688003961,
            e14: -0.5948405506461351,
            e23: -0.7311818480446213,
            e24: -0.17110276754166845,
            e34: 1.146878614321239,
            e0123: -0.5774426800027346,
            e0124: 0.3701561112904892,
            e0134: 0.1734581720194532,
            e0234: 2.05074021265165,
            e1234: -0.009383471636029593,
        };
        let r = lib::lc_hyperplane_motor(a0, a1);
        check("lc_hyperplane_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_hyperplane_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_hyperplane_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_hyperplane_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_hyperplane_motor", "e4", r.e4, 0.0, 1.0);
        check("lc_hyperplane_motor", "e012", r.e012, 0.0, 1.0);
        check("lc_hyperplane_motor", "e013", r.e013, 0.0, 1.0);
        check("lc_hyperplane_motor", "e014", r.e014, 0.0, 1.0);
        check("lc_hyperplane_motor", "e023", r.e023, 0.0, 1.0);
        check("lc_hyperplane_motor", "e024", r.e024, 0.0, 1.0);
        check("lc_hyperplane_motor", "e034", r.e034, 0.0, 1.0);
        check("lc_hyperplane_motor", "e123", r.e123, 0.0, 1.0);
        check("lc_hyperplane_motor", "e124", r.e124, 0.0, 1.0);
        check("lc_hyperplane_motor", "e134", r.e134, 0.0, 1.0);
        check("lc_hyperplane_motor", "e234", r.e234, 0.0, 1.0);
        check("lc_hyperplane_motor", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: -1.3317260112474751,
            e02: -1.0858607764045975,
            e03: 0.14800140673716375,
            e04: 0.6972113745969651,
            e12: 0.641406656483933,
            e13: -0.46767455700365096,
            e14: 1.7139768627183074,
            e23: -0.5574962569542843,
            e24: -1.7328418507224135,
            e34: -1.435405990791336,
        };
        let r = lib::lc_plane_plane(a0, a1);
        check("lc_plane_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.7328124639033639,
            e02: 0.21027053547181374,
            e03: 0.9517161789496301,
            e04: -0.3806320535596038,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.6578667140162612,
            e02: 0.3858438620617369,
            e03: -0.25777585071905906,
            e04: 2.074657704431921,
            e12: 0.9652817854746206,
            e13: -0.22810543534794434,
            e14: -0.09547504021497094,
            e23: 0.7599774787500145,
            e24: -0.8817521913989557,
            e34: -1.9330526511451154,
        };
        let r = lib::lc_plane_plane(a0, a1);
        check("lc_plane_plane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_line_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.5297198092182934,
            e013: -0.9759173194504197,
            e014: -0.34880771874388106,
            e023: -0.14076014290236108,
            e024: 0.9385759680057811,
            e034: 0.2034325028834089,
            e123: 0.9603971837806331,
            e124: 0.793173741063677,
            e134: 0.406075452691047,
            e234: -0.6548702004661613,
        };
        let r = lib::lc_plane_line(a0, a1);
        check("lc_plane_line", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_line", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_line", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_line", "e3", r.e3, 0.0, 1.0);
        check("lc_plane_line", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.2135571081189744,
            e02: -0.812380691352798,
            e03: -1.3094097546400734,
            e04: -0.061836338462536174,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.5107619051797023,
            e013: 1.0072383521191561,
            e014: -0.47733580627239225,
            e023: 0.403336970096417,
            e024: 1.3021274908879776,
            e034: -0.3503057337502724,
            e123: 1.3001197067547485,
            e124: 0.9944859728814152,
            e134: -0.9453923217016375,
            e234: 1.414087451714953,
        };
        let r = lib::lc_plane_line(a0, a1);
        check("lc_plane_line", "e0", r.e0, 0.0, 1.0);
        check("lc_plane_line", "e1", r.e1, 0.0, 1.0);
        check("lc_plane_line", "e2", r.e2, 0.0, 1.0);
        check("lc_plane_line", "e3", r.e3, 0.0, 1.0);
        check("lc_plane_line", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_point_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.949848822066542,
            e0124: 1.3300797962396547,
            e0134: -1.3395243653530708,
            e0234: -1.3288710860547432,
            e1234: -0.7861268418269985,
        };
        let r = lib::lc_plane_point(a0, a1);
        check("lc_plane_point", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_point", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_point", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_point", "e04", r.e04, 0.0, 1.0);
        check("lc_plane_point", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_point", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_point", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_point", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_point", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_point", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.3452266510207097,
            e02: -0.709523184553549,
            e03: 1.7768814727908913,
            e04: 0.9521281078794176,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.4806282103410468,
            e0124: 0.05135489670942036,
            e0134: -0.7306970087633213,
            e0234: 0.6799502420146336,
            e1234: 0.7985754145711582,
        };
        let r = lib::lc_plane_point(a0, a1);
        check("lc_plane_point", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_point", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_point", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_point", "e04", r.e04, 0.0, 1.0);
        check("lc_plane_point", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_point", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_point", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_point", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_point", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_point", "e34", r.e34, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_direction_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 1.5247565472384446,
            e0124: -0.3451813940061538,
            e0134: -0.17703691768071939,
            e0234: -0.5295291145732218,
        };
        let r = lib::lc_plane_direction(a0, a1);
        check("lc_plane_direction", "s", r.s, 0.0, 1.0);
        check("lc_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_direction", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.2212456777116295,
            e02: 0.16994968847014724,
            e03: -0.9878906869984129,
            e04: -0.625168943491723,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.0164815339547013,
            e0124: -0.4784644730970017,
            e0134: -0.003672450293322825,
            e0234: -0.6372492799373862,
        };
        let r = lib::lc_plane_direction(a0, a1);
        check("lc_plane_direction", "s", r.s, 0.0, 1.0);
        check("lc_plane_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_direction", "e04", r.e04, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_rotor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.4487100417800716,
            e12: 0.3071238649188934,
            e13: -0.23810171724090445,
            e14: -1.299988908730194,
            e23: -0.46043988871480757,
            e24: -0.8656266882214617,
            e34: -1.1392755084052837,
            e1234: 0.828367049791817,
        };
        let r = lib::lc_plane_rotor(a0, a1);
        check("lc_plane_rotor", "s", r.s, 0.0, 1.0);
        check("lc_plane_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_plane_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.13795826287066187,
            e02: -1.4390637007839773,
            e03: 0.3884187191236369,
            e04: -1.1599156594341427,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.7800930241963208,
            e12: 0.8658270635638846,
            e13: 1.0559922103301973,
            e14: -0.323799010695925,
            e23: 0.6876274767994932,
            e24: -0.8318696396942301,
            e34: 0.4179735281431111,
            e1234: -1.5176935065026336,
        };
        let r = lib::lc_plane_rotor(a0, a1);
        check("lc_plane_rotor", "s", r.s, 0.0, 1.0);
        check("lc_plane_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_plane_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_plane_motor_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.1033303684742717,
            e01: -0.5185192030822765,
            e02: 1.0023756836401643,
            e03: 1.0509240723749647,
            e04: 0.4623810467965508,
            e12: 0.4845047012639047,
            e13: -0.5774714723163448,
            e14: -0.43864573248797234,
            e23: 1.0705297371486993,
            e24: 0.6706562927181519,
            e34: -0.8954542426892266,
            e0123: 0.1423606431647768,
            e0124: -0.16510418463286317,
            e0134: 1.0292557308237762,
            e0234: -0.6772885938922543,
            e1234: 1.595535229144801,
        };
        let r = lib::lc_plane_motor(a0, a1);
        check("lc_plane_motor", "s", r.s, 0.0, 1.0);
        check("lc_plane_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_plane_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_plane_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_plane_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_plane_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_plane_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_plane_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.5605286847337826,
            e02: 1.0825453233274622,
            e03: -0.011164449394578535,
            e04: 0.09343187508290943,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.8941193242497104,
            e01: 0.5328952371279588,
            e02: 1.6905719168327276,
            e03: -0.6664948129838798,
            e04: -1.7444965970014858,
            e12: -0.9245912322189106,
            e13: 0.646093079344459,
            e14: -1.1240383574598234,
            e23: -0.7705138608514024,
            e24: 0.4780387569154782,
            e34: -0.34484744442439663,
            e0123: -0.23434441230609568,
            e0124: -0.046411340032822004,
            e0134: 0.05528672663701798,
            e0234: 0.11495811318244611,
            e1234: 0.09597333193088903,
        };
        let r = lib::lc_plane_motor(a0, a1);
        check("lc_plane_motor", "s", r.s, 0.0, 1.0);
        check("lc_plane_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_plane_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_plane_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_plane_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_plane_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_plane_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_plane_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_plane_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_plane_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_plane_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_plane_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_plane_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_plane_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_plane_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_plane_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_line_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.27548207027555843,
            e013: 1.1304977001582333,
            e014: -1.7720188685365883,
            e023: -0.24614553114751608,
            e024: 0.4703062113681767,
            e034: 0.1327930433101074,
            e123: 1.039101409225074,
            e124: 0.7611154408791206,
            e134: -0.10635973795205045,
            e234: -0.3100742694145738,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.3996261379445854,
            e013: -1.5473630125409146,
            e014: 1.6397283407746248,
            e023: -0.7604811511762669,
            e024: -0.49045719974796737,
            e034: -0.6951347751542578,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.01335242210142959,
            e013: -0.77480096998999,
            e014: 1.0447791687970212,
            e023: -1.6270455600745917,
            e024: 1.5593080642528625,
            e034: -1.3725127288302141,
            e123: 0.30879120968224577,
            e124: -1.4623308269862338,
            e134: 1.177758315848694,
            e234: 1.203776389434173,
        };
        let r = lib::lc_line_line(a0, a1);
        check("lc_line_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_line_point_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.018007092372802524,
            e0124: -2.147055657841377,
            e0134: -0.926877777398104,
            e0234: -0.3234539146022238,
            e1234: 1.5950551561879407,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
        check("lc_line_point", "e3", r.e3, 0.0, 1.0);
        check("lc_line_point", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.3101093464333782,
            e013: 0.5630524376570787,
            e014: 2.10810921664445,
            e023: 0.8099367875875383,
            e024: 1.0948388941034706,
            e034: 1.0621549996541912,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.9080387664381051,
            e0124: 0.709430456191077,
            e0134: 0.2111242449794255,
            e0234: 0.5590516413280046,
            e1234: 2.342817886388631,
        };
        let r = lib::lc_line_point(a0, a1);
        check("lc_line_point", "e0", r.e0, 0.0, 1.0);
        check("lc_line_point", "e1", r.e1, 0.0, 1.0);
        check("lc_line_point", "e2", r.e2, 0.0, 1.0);
        check("lc_line_point", "e3", r.e3, 0.0, 1.0);
        check("lc_line_point", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_line_direction_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.3711689864332535,
            e0124: -0.09017083616288689,
            e0134: 1.896252651971503,
            e0234: 0.9288445157547988,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_line_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_line_direction", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.6163570702180278,
            e013: 0.3662581111241083,
            e014: 0.30543785351826985,
            e023: -0.9175164401622938,
            e024: -0.4432778548691274,
            e034: 1.7454598511972248,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.7166809974571333,
            e0124: -1.2476452047971616,
            e0134: -0.9886212809135466,
            e0234: -0.036472866226397505,
        };
        let r = lib::lc_line_direction(a0, a1);
        check("lc_line_direction", "e0", r.e0, 0.0, 1.0);
        check("lc_line_direction", "e1", r.e1, 0.0, 1.0);
        check("lc_line_direction", "e2", r.e2, 0.0, 1.0);
        check("lc_line_direction", "e3", r.e3, 0.0, 1.0);
        check("lc_line_direction", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_line_rotor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.4230698332560484,
            e12: -1.585985152664864,
            e13: -0.785041921353087,
            e14: -0.41919537765481624,
            e23: -1.0296829852653882,
            e24: 0.27172660004273086,
            e34: 0.40521121048601383,
            e1234: 0.24948686628314404,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_line_rotor", "e3", r.e3, 0.0, 1.0);
        check("lc_line_rotor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.32418327038085193,
            e013: 0.009432940228200837,
            e014: -0.44549909720896463,
            e023: 0.4305735844270367,
            e024: 0.5417046488671061,
            e034: 0.009624075676553797,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.3121080452328175,
            e12: 0.137407279665127,
            e13: 0.7922231548023585,
            e14: -0.7035851335164626,
            e23: 1.2419563669493106,
            e24: 0.8614601423570684,
            e34: -1.2980249659535397,
            e1234: 0.27379856664786756,
        };
        let r = lib::lc_line_rotor(a0, a1);
        check("lc_line_rotor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_rotor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_rotor", "e2", r.e2, 0.0, 1.0);
        check("lc_line_rotor", "e3", r.e3, 0.0, 1.0);
        check("lc_line_rotor", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_line_motor_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.6004662370746537,
            e01: -1.6311731478755074,
            e02: -0.593463858526524,
            e03: -0.5504607687889107,
            e04: 0.08854261991267545,
            e12: 0.5236480802059781,
            e13: -1.8528925370970792,
            e14: -0.48668963554707306,
            e23: -1.9049102983878248,
            e24: 0.4508552697420287,
            e34: 1.4300362422137964,
            e0123: 0.9292358249043298,
            e0124: -2.544058902675481,
            e0134: -1.0037772963293212,
            e0234: 2.506303382825292,
            e1234: -0.32035105796330055,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_line_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_line_motor", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 0.553337083671117,
            e013: 1.887893868681644,
            e014: 2.2618232865908423,
            e023: 0.18271101214569743,
            e024: 0.5013557656670332,
            e034: -1.0682767643609876,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.706909395332452,
            e01: 0.3092159762356933,
            e02: 1.1243974470815608,
            e03: 0.21171355310650483,
            e04: -1.9887405721521825,
            e12: -0.11919360556967365,
            e13: 1.618870619787696,
            e14: 0.28872281709179154,
            e23: -0.18673963477168673,
            e24: 0.9285230087039399,
            e34: -0.5853193746101091,
            e0123: 0.13964589849068634,
            e0124: 0.30375510096445835,
            e0134: -0.13209594660447355,
            e0234: 0.8918256747118036,
            e1234: 0.1388246011857307,
        };
        let r = lib::lc_line_motor(a0, a1);
        check("lc_line_motor", "e0", r.e0, 0.0, 1.0);
        check("lc_line_motor", "e1", r.e1, 0.0, 1.0);
        check("lc_line_motor", "e2", r.e2, 0.0, 1.0);
        check("lc_line_motor", "e3", r.e3, 0.0, 1.0);
        check("lc_line_motor", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_point_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.08891142448865992,
            e0124: 0.3723088422482083,
            e0134: -0.5191003869685743,
            e0234: 0.50381566908632,
            e1234: 0.404248303274601,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.6335091346796996,
            e0124: 0.10917227082891451,
            e0134: 0.42223389961765123,
            e0234: 0.7690587209990192,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.7858758813292637,
            e0124: 0.260668416425268,
            e0134: -0.7862724053881546,
            e0234: 1.2134312207947906,
            e1234: 0.27128937013084675,
        };
        let r = lib::lc_point_point(a0, a1);
        check("lc_point_point", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_point_rotor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -0.36070085931970314,
            e12: 0.26956880934551547,
            e13: -1.3680218664714965,
            e14: 1.0818693125276435,
            e23: -0.16772592498232428,
            e24: -0.7462308069876428,
            e34: 0.9988574897153443,
            e1234: -0.33305322867660625,
        };
        let r = lib::lc_point_rotor(a0, a1);
        check("lc_point_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -0.43254169136933435,
            e0124: -2.6968958028941445,
            e0134: 0.43786974887311275,
            e0234: -0.9826388630773549,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: -1.3508998719674918,
            e12: -0.8500348609088155,
            e13: 0.6804209061256448,
            e14: 0.6856290600605336,
            e23: 0.28543076325213274,
            e24: 1.9942780846211439,
            e34: -0.2030692183409136,
            e1234: -0.09782583258737187,
        };
        let r = lib::lc_point_rotor(a0, a1);
        check("lc_point_rotor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_point_motor_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -1.738254759288201,
            e01: -0.7269336532870696,
            e02: 0.356660863584162,
            e03: 0.2975970094915842,
            e04: 0.3093892594098765,
            e12: -1.6226957169967346,
            e13: 1.0979356556252324,
            e14: 0.27886078226137645,
            e23: 0.5388228087757152,
            e24: 0.16885883986222935,
            e34: -1.783870783997827,
            e0123: 0.9911391186048872,
            e0124: -0.5968657223075816,
            e0134: -0.6446315862489642,
            e0234: 0.010174105404646182,
            e1234: -0.08475491093405238,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 1.7377243654636392,
            e0124: 0.6310021402763086,
            e0134: 1.2300082517237994,
            e0234: -1.0841963909301913,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.643834001753635,
            e01: -0.02515913483126862,
            e02: 0.49698284974421586,
            e03: -0.2615901983198673,
            e04: 0.3339004380743608,
            e12: -0.6321753966591019,
            e13: -0.5450736442077161,
            e14: -0.5378265677766009,
            e23: 0.3173730996051917,
            e24: -0.9641396223912574,
            e34: 0.31888898203233157,
            e0123: -1.056277560709748,
            e0124: -0.1517258186673577,
            e0134: 0.09001637935682946,
            e0234: -0.6331763543831401,
            e1234: -0.6396461440298666,
        };
        let r = lib::lc_point_motor(a0, a1);
        check("lc_point_motor", "s", r, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_hyperplane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.09250907941739904,
            e1: 1.1369425751925801,
            e2: -1.4566772034790745,
            e3: -2.85845318994467,
            e4: -1.6208627313732913,
        };
        let r = lib::lc_rotor_hyperplane(a0, a1);
        check("lc_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1856405193358335,
            e12: 1.66665020156251,
            e13: 1.0123668323137305,
            e14: -1.35111175368197,
            e23: -0.11980011550256534,
            e24: 0.6184034690142626,
            e34: -0.770019064300207,
            e1234: -1.1119817317745353,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::lc_rotor_hyperplane(a0, a1);
        check("lc_rotor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 1.4119395851318868,
            e02: -0.8097971350631371,
            e03: 0.484659583789104,
            e04: 0.14067878980522552,
            e12: 0.31612922435364865,
            e13: 0.917689387514791,
            e14: 0.8059012906533722,
            e23: 1.1023943550600543,
            e24: 0.20648782673671257,
            e34: -0.3321348171789537,
        };
        let r = lib::lc_rotor_plane(a0, a1);
        check("lc_rotor_plane", "s", r.s, 0.0, 1.0);
        check("lc_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.05133748972249945,
            e12: -0.4973712897052849,
            e13: 1.0099686330146038,
            e14: 3.024029665988761,
            e23: -0.4191463089140702,
            e24: -0.060524035460912104,
            e34: 2.0750359269345346,
            e1234: -1.2905921317761868,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::lc_rotor_plane(a0, a1);
        check("lc_rotor_plane", "s", r.s, 0.0, 1.0);
        check("lc_rotor_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_plane", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.4784281208861951,
            e013: 0.956619982587777,
            e014: -1.4686607951889696,
            e023: -1.1401258859293586,
            e024: -0.12572902194525687,
            e034: -1.3555075207615752,
            e123: -0.1586378013898204,
            e124: -1.8047770979327264,
            e134: -1.6715946048349235,
            e234: -1.470589999152789,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("lc_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("lc_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("lc_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("lc_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("lc_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("lc_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("lc_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("lc_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("lc_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.5471921847364388,
            e12: -1.7176212159987432,
            e13: -0.13675995481605732,
            e14: 0.44637676759135914,
            e23: -0.328198365313,
            e24: 0.3209778010275887,
            e34: 0.23156740058411146,
            e1234: -1.9170116894923217,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::lc_rotor_line(a0, a1);
        check("lc_rotor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_rotor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_rotor_line", "e2", r.e2, 0.0, 1.0);
        check("lc_rotor_line", "e3", r.e3, 0.0, 1.0);
        check("lc_rotor_line", "e4", r.e4, 0.0, 1.0);
        check("lc_rotor_line", "e012", r.e012, 0.0, 1.0);
        check("lc_rotor_line", "e013", r.e013, 0.0, 1.0);
        check("lc_rotor_line", "e014", r.e014, 0.0, 1.0);
        check("lc_rotor_line", "e023", r.e023, 0.0, 1.0);
        check("lc_rotor_line", "e024", r.e024, 0.0, 1.0);
        check("lc_rotor_line", "e034", r.e034, 0.0, 1.0);
        check("lc_rotor_line", "e123", r.e123, 0.0, 1.0);
        check("lc_rotor_line", "e124", r.e124, 0.0, 1.0);
        check("lc_rotor_line", "e134", r.e134, 0.0, 1.0);
        check("lc_rotor_line", "e234", r.e234, 0.0, 1.0);
        check("lc_rotor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.050040254078926545,
            e0124: -0.4967910957709333,
            e0134: -0.21589648558102853,
            e0234: -3.06580275625546,
            e1234: 0.4728294464780973,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "s", r.s, 0.0, 1.0);
        check("lc_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_point", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_point", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_point", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_point", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_point", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_point", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_point", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_point", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_point", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.2580148407474071,
            e12: -1.437570625458676,
            e13: 0.813181321924841,
            e14: 1.6856881531305172,
            e23: -0.2893390631038441,
            e24: 0.9160979988473156,
            e34: -0.0887155837039895,
            e1234: 0.6294057923857008,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_rotor_point(a0, a1);
        check("lc_rotor_point", "s", r.s, 0.0, 1.0);
        check("lc_rotor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_point", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_point", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_point", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_point", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_point", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_point", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_point", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_point", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_point", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 2.4110051710943097,
            e0124: 0.31587761726013736,
            e0134: 1.3293631341697436,
            e0234: -0.13495861936455228,
        };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "s", r.s, 0.0, 1.0);
        check("lc_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_direction", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_direction", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_direction", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_direction", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_direction", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_direction", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_direction", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.4155848566618901,
            e12: -1.1953221996967,
            e13: -1.6396625869769192,
            e14: 1.4966390138510857,
            e23: -0.21152764683035868,
            e24: 0.48731646156917413,
            e34: -1.2227404040564929,
            e1234: 0.7646858398489997,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::lc_rotor_direction(a0, a1);
        check("lc_rotor_direction", "s", r.s, 0.0, 1.0);
        check("lc_rotor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_direction", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_direction", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_direction", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_direction", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_direction", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_direction", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_direction", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.751149364536199,
            e12: -0.528055745140782,
            e13: -0.47593532698212154,
            e14: -1.802710286495566,
            e23: 0.0986454678671447,
            e24: -0.5515514578365289,
            e34: 0.6939285333331777,
            e1234: -0.9026334562057632,
        };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 0.20870858831386732,
            e12: -0.796028147440855,
            e13: 0.12972788564176857,
            e14: -1.9378117188476929,
            e23: -1.233990233304161,
            e24: 0.6947519030272836,
            e34: 0.3186312665604163,
            e1234: -1.1489898004831733,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_rotor_rotor(a0, a1);
        check("lc_rotor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_translator_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.44444156833749865,
            e01: 0.254582504374662,
            e02: 1.396222425643706,
            e03: 0.324528866864839,
            e04: -0.11254359359216899,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_translator", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1.1438020110553664,
            e12: 1.214440855575709,
            e13: -0.32636300895709447,
            e14: -1.6129324251229544,
            e23: 1.14055085262668,
            e24: -0.3189238281650542,
            e34: 1.1185939123522957,
            e1234: -0.06668590595983775,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::lc_rotor_translator(a0, a1);
        check("lc_rotor_translator", "s", r.s, 0.0, 1.0);
        check("lc_rotor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_translator", "e04", r.e04, 0.0, 1.0);
    }
}

#[test]
fn lc_rotor_motor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.8033827527177774,
            e01: 1.5094242560525737,
            e02: 0.1506520870045268,
            e03: -0.36553991069822434,
            e04: 0.23310982536012817,
            e12: -0.05694626742049365,
            e13: 0.5755825021359349,
            e14: -0.1969471683694813,
            e23: -1.7377156739874422,
            e24: 0.6332287785558712,
            e34: 0.340743942593698,
            e0123: -2.3833369407339378,
            e0124: 1.429579367412946,
            e0134: 0.5698668660457124,
            e0234: 1.6710963936145018,
            e1234: -0.2642657152176169,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.41644448718790317,
            e12: -0.06379970429593111,
            e13: 1.472335575151924,
            e14: -0.8230658873457211,
            e23: -0.39582090561837546,
            e24: 1.003413899845045,
            e34: -0.39957893614926177,
            e1234: 1.333266679767459,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_rotor_motor(a0, a1);
        check("lc_rotor_motor", "s", r.s, 0.0, 1.0);
        check("lc_rotor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_rotor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_rotor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_rotor_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_rotor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_rotor_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_rotor_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_rotor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_rotor_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_rotor_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_rotor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_rotor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_rotor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_rotor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_rotor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_translator_hyperplane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.8654922784968876,
            e1: 0.2881163452848955,
            e2: -1.907528519114514,
            e3: -1.0333458748395339,
            e4: 0.03472851135808442,
        };
        let r = lib::lc_translator_hyperplane(a0, a1);
        check("lc_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.30227955257421224,
            e01: -0.4824028280389211,
            e02: -0.524642210558215,
            e03: -2.2272131420584182,
            e04: 0.39720142926964624,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::lc_translator_hyperplane(a0, a1);
        check("lc_translator_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_translator_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_translator_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_translator_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_translator_hyperplane", "e4", r.e4, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Plane {
            e01: -1.1854420200870555,
            e02: -1.1932516910562418,
            e03: 0.13116160009755434,
            e04: 1.1176534662688036,
            e12: -0.06964593582231494,
            e13: -0.8866613851408051,
            e14: -1.3177650257257456,
            e23: -0.47450289236216137,
            e24: -1.0491990416975532,
            e34: -0.8074488523005398,
        };
        let r = lib::lc_translator_plane(a0, a1);
        check("lc_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_plane", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.028288223251164143,
            e01: 0.9063107844031171,
            e02: 0.42109487215091235,
            e03: -0.5968131127043522,
            e04: -1.2901100578450948,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::lc_translator_plane(a0, a1);
        check("lc_translator_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_translator_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_plane", "e34", r.e34, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.3330384429898435,
            e013: -0.6660579919859783,
            e014: 0.22139521479948285,
            e023: 0.3433949529965018,
            e024: -1.462994061958717,
            e034: 1.2005646141521233,
            e123: -0.6263088223783059,
            e124: 0.054666693679852614,
            e134: 1.1905555048358396,
            e234: -0.22611350280468748,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e012", r.e012, 0.0, 1.0);
        check("lc_translator_line", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_line", "e014", r.e014, 0.0, 1.0);
        check("lc_translator_line", "e023", r.e023, 0.0, 1.0);
        check("lc_translator_line", "e024", r.e024, 0.0, 1.0);
        check("lc_translator_line", "e034", r.e034, 0.0, 1.0);
        check("lc_translator_line", "e123", r.e123, 0.0, 1.0);
        check("lc_translator_line", "e124", r.e124, 0.0, 1.0);
        check("lc_translator_line", "e134", r.e134, 0.0, 1.0);
        check("lc_translator_line", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.210161297803114,
            e01: 0.970139600586284,
            e02: -0.4636940762340334,
            e03: 0.20182928181134516,
            e04: 0.8242767121368613,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::lc_translator_line(a0, a1);
        check("lc_translator_line", "e012", r.e012, 0.0, 1.0);
        check("lc_translator_line", "e013", r.e013, 0.0, 1.0);
        check("lc_translator_line", "e014", r.e014, 0.0, 1.0);
        check("lc_translator_line", "e023", r.e023, 0.0, 1.0);
        check("lc_translator_line", "e024", r.e024, 0.0, 1.0);
        check("lc_translator_line", "e034", r.e034, 0.0, 1.0);
        check("lc_translator_line", "e123", r.e123, 0.0, 1.0);
        check("lc_translator_line", "e124", r.e124, 0.0, 1.0);
        check("lc_translator_line", "e134", r.e134, 0.0, 1.0);
        check("lc_translator_line", "e234", r.e234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Point {
            e0123: -2.448496037753373,
            e0124: -0.46486159894633844,
            e0134: 1.0623663320929322,
            e0234: -0.3410469164750234,
            e1234: 0.448840966721478,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_translator_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.7638325529853376,
            e01: -2.0804420445824134,
            e02: -0.03165660367133652,
            e03: 0.4760670773217467,
            e04: 0.09349831945918775,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_translator_point(a0, a1);
        check("lc_translator_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_translator_point", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.3458362295481394,
            e0124: 1.4934380732531745,
            e0134: 0.4117219600769222,
            e0234: 0.7581571648437203,
        };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.4104637718272035,
            e01: 0.21136643771572966,
            e02: 1.047529509526719,
            e03: 0.1596061594858653,
            e04: 1.0330245832445768,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::lc_translator_direction(a0, a1);
        check("lc_translator_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_direction", "e0234", r.e0234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Rotor {
            s: 1.3967064338506514,
            e12: 1.1742107241926683,
            e13: -0.043212940839383616,
            e14: -0.1173790177229981,
            e23: -0.23410696896703617,
            e24: 1.5016828482135194,
            e34: 0.4792195140374148,
            e1234: 0.17956136391473726,
        };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.10335143324163089,
            e01: -0.5781254744269334,
            e02: 0.5610597075722398,
            e03: 0.22549945026368926,
            e04: -0.47803004400386906,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_translator_rotor(a0, a1);
        check("lc_translator_rotor", "s", r.s, 0.0, 1.0);
        check("lc_translator_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_translator_rotor", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Translator {
            s: -0.13632904326768233,
            e01: -1.3032616710732172,
            e02: 0.8298786879455177,
            e03: -0.6310880781487549,
            e04: 0.9679711516551065,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_translator", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: 0.13315662338958834,
            e01: 1.033195866882996,
            e02: -0.943529631810426,
            e03: 0.3269608979305642,
            e04: 1.2379337685507297,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::lc_translator_translator(a0, a1);
        check("lc_translator_translator", "s", r.s, 0.0, 1.0);
        check("lc_translator_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_translator", "e04", r.e04, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Motor {
            s: -0.5567755988283576,
            e01: -1.5287233906413356,
            e02: -0.059913000575637844,
            e03: -0.26460803535883454,
            e04: -0.009950686310865526,
            e12: -1.3356114914217643,
            e13: 0.14616168519670872,
            e14: 1.3848454225265097,
            e23: 0.1717088159560497,
            e24: -1.1031936200158434,
            e34: 0.22068733370600188,
            e0123: -0.23352709624701404,
            e0124: -0.6749921213241715,
            e0134: -0.9284365199596767,
            e0234: 2.466271447229626,
            e1234: -1.067701646322575,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -1.8307701357164106,
            e01: 0.8940817891220629,
            e02: 0.0538647913201606,
            e03: -1.9310206582477372,
            e04: 1.0520979125200856,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_translator_motor(a0, a1);
        check("lc_translator_motor", "s", r.s, 0.0, 1.0);
        check("lc_translator_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_translator_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_translator_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_translator_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_translator_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_translator_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_translator_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_translator_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_translator_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_translator_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_translator_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_translator_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_translator_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_translator_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_translator_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_hyperplane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.9921936060320878,
            e1: 0.521889201760633,
            e2: 1.2619396907586315,
            e3: 1.553136165554487,
            e4: -0.35508103574519806,
        };
        let r = lib::lc_motor_hyperplane(a0, a1);
        check("lc_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.8794769650963573,
            e01: -0.8538396161533298,
            e02: -0.7000280044483247,
            e03: -1.2581110428619635,
            e04: 1.8081006350631916,
            e12: 1.247290472316976,
            e13: -1.4180920150567113,
            e14: -2.8611744663523697,
            e23: 0.08156229892405154,
            e24: -1.4848304133818977,
            e34: -0.6481954096800321,
            e0123: -0.9176032924996428,
            e0124: -0.9106934120230381,
            e0134: -0.2700640725263125,
            e0234: -2.853910733675599,
            e1234: 0.9835962018803949,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::lc_motor_hyperplane(a0, a1);
        check("lc_motor_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: -0.629066709525303,
            e02: -0.13499082845455818,
            e03: 1.3412992648849258,
            e04: 1.113343360019496,
            e12: -0.333610749866276,
            e13: -0.3981291549776692,
            e14: -0.21922324554414271,
            e23: -1.949715699164898,
            e24: 0.4975443902121585,
            e34: 0.21878614089228562,
        };
        let r = lib::lc_motor_plane(a0, a1);
        check("lc_motor_plane", "s", r.s, 0.0, 1.0);
        check("lc_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -1.5100270680917658,
            e01: -2.1262750910276482,
            e02: -0.3200870159985335,
            e03: -0.3572178534537681,
            e04: -1.611935200254268,
            e12: -0.795997352765184,
            e13: 1.6613095032763356,
            e14: 2.43590001118381,
            e23: 0.15501653099583892,
            e24: -0.6362379766041155,
            e34: -1.4005460348620726,
            e0123: -0.9300472647382408,
            e0124: -0.02424242245456116,
            e0134: -0.35249918796672963,
            e0234: 1.0661806075778073,
            e1234: 0.18583387494802284,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::lc_motor_plane(a0, a1);
        check("lc_motor_plane", "s", r.s, 0.0, 1.0);
        check("lc_motor_plane", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_plane", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_plane", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_plane", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_plane", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_plane", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_plane", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_plane", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_plane", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_plane", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_plane", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_plane", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_plane", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_plane", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_plane", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 1.547003744835013,
            e013: -0.6020386209078189,
            e014: 0.45936845926133174,
            e023: -0.30023987397354523,
            e024: -1.2945358329744951,
            e034: 2.3432735046932627,
            e123: -2.3053526715249832,
            e124: 0.5517345933487668,
            e134: -1.7136738711960267,
            e234: 1.5640083767057125,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_line", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_line", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_line", "e4", r.e4, 0.0, 1.0);
        check("lc_motor_line", "e012", r.e012, 0.0, 1.0);
        check("lc_motor_line", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_line", "e014", r.e014, 0.0, 1.0);
        check("lc_motor_line", "e023", r.e023, 0.0, 1.0);
        check("lc_motor_line", "e024", r.e024, 0.0, 1.0);
        check("lc_motor_line", "e034", r.e034, 0.0, 1.0);
        check("lc_motor_line", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_line", "e124", r.e124, 0.0, 1.0);
        check("lc_motor_line", "e134", r.e134, 0.0, 1.0);
        check("lc_motor_line", "e234", r.e234, 0.0, 1.0);
        check("lc_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5835686490076353,
            e01: 0.3148086301877485,
            e02: -0.7165075846559182,
            e03: 0.8382489393504294,
            e04: 0.32746533914541126,
            e12: 0.7898588482348071,
            e13: 1.2452236320898056,
            e14: 0.5855852832115523,
            e23: -0.36804129067744507,
            e24: -2.8195335189767055,
            e34: -0.48525086070344253,
            e0123: 1.211918163246113,
            e0124: 1.381483778598815,
            e0134: 2.0821604181692477,
            e0234: -1.1824026926066353,
            e1234: -1.156096406930659,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::lc_motor_line(a0, a1);
        check("lc_motor_line", "e0", r.e0, 0.0, 1.0);
        check("lc_motor_line", "e1", r.e1, 0.0, 1.0);
        check("lc_motor_line", "e2", r.e2, 0.0, 1.0);
        check("lc_motor_line", "e3", r.e3, 0.0, 1.0);
        check("lc_motor_line", "e4", r.e4, 0.0, 1.0);
        check("lc_motor_line", "e012", r.e012, 0.0, 1.0);
        check("lc_motor_line", "e013", r.e013, 0.0, 1.0);
        check("lc_motor_line", "e014", r.e014, 0.0, 1.0);
        check("lc_motor_line", "e023", r.e023, 0.0, 1.0);
        check("lc_motor_line", "e024", r.e024, 0.0, 1.0);
        check("lc_motor_line", "e034", r.e034, 0.0, 1.0);
        check("lc_motor_line", "e123", r.e123, 0.0, 1.0);
        check("lc_motor_line", "e124", r.e124, 0.0, 1.0);
        check("lc_motor_line", "e134", r.e134, 0.0, 1.0);
        check("lc_motor_line", "e234", r.e234, 0.0, 1.0);
        check("lc_motor_line", "e01234", r.e01234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: 0.8430250848301953,
            e0124: -1.0082973345576556,
            e0134: -0.0005986841090256687,
            e0234: -0.5241197166290295,
            e1234: 0.1959494748329024,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "s", r.s, 0.0, 1.0);
        check("lc_motor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_point", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_point", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_point", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_point", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_point", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_point", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_point", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_point", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_point", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.9301819005953013,
            e01: -1.4593888445026282,
            e02: -0.8059298261975808,
            e03: -0.016628452914381985,
            e04: -0.9105080963062847,
            e12: 0.7490603497604191,
            e13: -0.774951636999134,
            e14: -0.1283103040533552,
            e23: 0.7813146752536446,
            e24: -0.1540827422752168,
            e34: 0.6163403768360857,
            e0123: 0.3998802947414885,
            e0124: -1.0206812144716815,
            e0134: 1.8138613663796699,
            e0234: -1.752284207533716,
            e1234: 1.27336427116256,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_motor_point(a0, a1);
        check("lc_motor_point", "s", r.s, 0.0, 1.0);
        check("lc_motor_point", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_point", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_point", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_point", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_point", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_point", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_point", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_point", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_point", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_point", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_point", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_point", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_point", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_point", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -0.18977976612605066,
            e0124: 1.2248044021377236,
            e0134: -0.7211854980481908,
            e0234: -0.753516297525952,
        };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "s", r.s, 0.0, 1.0);
        check("lc_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_direction", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_direction", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_direction", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_direction", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_direction", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_direction", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_direction", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.5072992652277534,
            e01: -0.09278409422977518,
            e02: -0.08820604165098682,
            e03: 0.9829593440833626,
            e04: 0.3184423677374248,
            e12: -0.48733752685127374,
            e13: 0.6967409064424668,
            e14: -0.5938381906364759,
            e23: -0.8522146791257802,
            e24: -0.05640258766234995,
            e34: -0.13340458485621412,
            e0123: -0.7720990297500766,
            e0124: 0.7719401902956902,
            e0134: 0.048041387782976584,
            e0234: 1.0198271758029258,
            e1234: 0.3718756097391608,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::lc_motor_direction(a0, a1);
        check("lc_motor_direction", "s", r.s, 0.0, 1.0);
        check("lc_motor_direction", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_direction", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_direction", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_direction", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_direction", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_direction", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_direction", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_direction", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_direction", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_direction", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_direction", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_direction", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_direction", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_direction", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_direction", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_rotor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Rotor {
            s: 0.6583226842087391,
            e12: -0.37777955898126775,
            e13: 0.43118759204457396,
            e14: 0.3015838936040529,
            e23: -0.976434737318728,
            e24: -0.38617354626304623,
            e34: 2.471083112755161,
            e1234: 0.4014927634332619,
        };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -0.5492954560383618,
            e01: -0.8684449228867266,
            e02: 1.9193177750095134,
            e03: 0.268391063719782,
            e04: 0.8313521806256644,
            e12: 0.745449317925495,
            e13: -0.290262779342182,
            e14: 2.207884562595566,
            e23: 0.594342546296587,
            e24: -0.1208794207478041,
            e34: -0.7807976717860522,
            e0123: 0.42342870699820423,
            e0124: 0.8037107036521753,
            e0134: 0.824582901016882,
            e0234: -0.9679901899365222,
            e1234: 0.06307839106693289,
        };
        let a1 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_motor_rotor(a0, a1);
        check("lc_motor_rotor", "s", r.s, 0.0, 1.0);
        check("lc_motor_rotor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_rotor", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_rotor", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_rotor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_rotor", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_rotor", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_rotor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_translator_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Translator {
            s: 0.9439303957449644,
            e01: -0.11568667142917341,
            e02: -0.5481998233977983,
            e03: -1.089461127286715,
            e04: 0.37653931371073673,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_translator", "e04", r.e04, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.11441303273010674,
            e01: -0.20944452899002647,
            e02: 0.2637690480006494,
            e03: 1.4650172913565136,
            e04: 0.499206769602184,
            e12: -1.8627090311342547,
            e13: 0.9928243840681864,
            e14: -1.1894309143911033,
            e23: 0.4656120372866839,
            e24: -2.1115129871918756,
            e34: -2.041968704969299,
            e0123: 2.0365920269205593,
            e0124: -0.39465325074301466,
            e0134: -0.428829341252585,
            e0234: 0.8775117560111252,
            e1234: 1.2437943548333938,
        };
        let a1 = lib::Translator {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let r = lib::lc_motor_translator(a0, a1);
        check("lc_motor_translator", "s", r.s, 0.0, 1.0);
        check("lc_motor_translator", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_translator", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_translator", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_translator", "e04", r.e04, 0.0, 1.0);
    }
}

#[test]
fn lc_motor_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Motor {
            s: 0.2790540009235781,
            e01: 0.491911441553946,
            e02: -0.7398540669848348,
            e03: 0.3038255606655851,
            e04: -0.24706813155844137,
            e12: -0.023705160960294746,
            e13: -0.09206279817296685,
            e14: -0.2468381209009261,
            e23: 0.856656737797855,
            e24: 0.09323627576111625,
            e34: 2.295856299852342,
            e0123: -1.06419803430331,
            e0124: 0.7394000776596039,
            e0134: 1.4566513297738384,
            e0234: 1.533299144401817,
            e1234: -1.4874437075722815,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.26565886281745615,
            e01: 0.2644379906708179,
            e02: -0.10071435737814244,
            e03: 0.1713957905579878,
            e04: 0.2881660190046858,
            e12: -0.3399156409884164,
            e13: 1.0389418681775788,
            e14: -0.03493433275513896,
            e23: 1.0735664674101135,
            e24: -0.1932104012731074,
            e34: -0.6804803970468255,
            e0123: 0.565355061169231,
            e0124: -0.7339432341538518,
            e0134: 2.261111762850483,
            e0234: -0.2702506910419415,
            e1234: 0.4629460700677003,
        };
        let a1 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::lc_motor_motor(a0, a1);
        check("lc_motor_motor", "s", r.s, 0.0, 1.0);
        check("lc_motor_motor", "e01", r.e01, 0.0, 1.0);
        check("lc_motor_motor", "e02", r.e02, 0.0, 1.0);
        check("lc_motor_motor", "e03", r.e03, 0.0, 1.0);
        check("lc_motor_motor", "e04", r.e04, 0.0, 1.0);
        check("lc_motor_motor", "e12", r.e12, 0.0, 1.0);
        check("lc_motor_motor", "e13", r.e13, 0.0, 1.0);
        check("lc_motor_motor", "e14", r.e14, 0.0, 1.0);
        check("lc_motor_motor", "e23", r.e23, 0.0, 1.0);
        check("lc_motor_motor", "e24", r.e24, 0.0, 1.0);
        check("lc_motor_motor", "e34", r.e34, 0.0, 1.0);
        check("lc_motor_motor", "e0123", r.e0123, 0.0, 1.0);
        check("lc_motor_motor", "e0124", r.e0124, 0.0, 1.0);
        check("lc_motor_motor", "e0134", r.e0134, 0.0, 1.0);
        check("lc_motor_motor", "e0234", r.e0234, 0.0, 1.0);
        check("lc_motor_motor", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn motor_on_hyperplane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.32903035825755417,
            e1: 2.293920709132052,
            e2: -0.5580151288236864,
            e3: -1.032694376450849,
            e4: -1.5771236978606105,
        };
        let r = lib::motor_on_hyperplane(a0, a1);
        check(
            "motor_on_hyperplane",
            "e0",
            r.e0,
            0.3290303582576,
            2.293920709132,
        );
        check(
            "motor_on_hyperplane",
            "e1",
            r.e1,
            2.293920709132,
            2.293920709132,
        );
        check(
            "motor_on_hyperplane",
            "e2",
            r.e2,
            -0.5580151288237,
            2.293920709132,
        );
        check(
            "motor_on_hyperplane",
            "e3",
            r.e3,
            -1.032694376451,
            2.293920709132,
        );
        check(
            "motor_on_hyperplane",
            "e4",
            r.e4,
            -1.577123697861,
            2.293920709132,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 1.484413418921616,
            e02: -0.25316168245297005,
            e03: -0.48704486322423335,
            e04: -0.1733388700263233,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.9590106174378985,
            e1: 1.0438097649813847,
            e2: 1.1458659561864817,
            e3: 0.42089407530815665,
            e4: -1.834197673016848,
        };
        let r = lib::motor_on_hyperplane(a0, a1);
        check(
            "motor_on_hyperplane",
            "e0",
            r.e0,
            1.785588029185,
            1.834197673017,
        );
        check(
            "motor_on_hyperplane",
            "e1",
            r.e1,
            1.043809764981,
            1.834197673017,
        );
        check(
            "motor_on_hyperplane",
            "e2",
            r.e2,
            1.145865956186,
            1.834197673017,
        );
        check(
            "motor_on_hyperplane",
            "e3",
            r.e3,
            0.4208940753082,
            1.834197673017,
        );
        check(
            "motor_on_hyperplane",
            "e4",
            r.e4,
            -1.834197673017,
            1.834197673017,
        );
    }
}

#[test]
fn motor_on_plane_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.7385713986253303,
            e02: -1.5172955945966338,
            e03: 0.8948472148831393,
            e04: -1.6194230139495018,
            e12: 0.07895280692932877,
            e13: 0.37747335737565046,
            e14: -0.6767819954803427,
            e23: 0.9201171792440473,
            e24: -1.144539448277361,
            e34: 0.7005045398532618,
        };
        let r = lib::motor_on_plane(a0, a1);
        check(
            "motor_on_plane",
            "e01",
            r.e01,
            0.7385713986253,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e02",
            r.e02,
            -1.517295594597,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e03",
            r.e03,
            0.8948472148831,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e04",
            r.e04,
            -1.61942301395,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e12",
            r.e12,
            0.07895280692933,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e13",
            r.e13,
            0.3774733573757,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e14",
            r.e14,
            -0.6767819954803,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e23",
            r.e23,
            0.920117179244,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e24",
            r.e24,
            -1.144539448277,
            1.61942301395,
        );
        check(
            "motor_on_plane",
            "e34",
            r.e34,
            0.7005045398533,
            1.61942301395,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: -0.7298324336236537,
            e02: -0.3055854661625163,
            e03: 1.7088976859004992,
            e04: 0.10616867753512003,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.13136158905141399,
            e02: -1.0160366945371204,
            e03: -0.7508572981055394,
            e04: -0.414461085233104,
            e12: 0.5132692267631833,
            e13: -0.6009836496435096,
            e14: 1.1718824063804263,
            e23: -0.780911533947402,
            e24: 1.3123585581548953,
            e34: 1.266459691994112,
        };
        let r = lib::motor_on_plane(a0, a1);
        check(
            "motor_on_plane",
            "e01",
            r.e01,
            2.250261546562,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e02",
            r.e02,
            0.6250953290865,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e03",
            r.e03,
            0.3347311500341,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e04",
            r.e04,
            1.401408007966,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e12",
            r.e12,
            0.5132692267632,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e13",
            r.e13,
            -0.6009836496435,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e14",
            r.e14,
            1.17188240638,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e23",
            r.e23,
            -0.7809115339474,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e24",
            r.e24,
            1.312358558155,
            2.250261546562,
        );
        check(
            "motor_on_plane",
            "e34",
            r.e34,
            1.266459691994,
            2.250261546562,
        );
    }
}

#[test]
fn motor_on_line_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.0013262726321695518,
            e013: 0.6412682236662476,
            e014: -0.4435317628833489,
            e023: -0.7611825371105367,
            e024: -0.34472590140550696,
            e034: -1.7603218575396986,
            e123: 1.3001281318538385,
            e124: 2.027072620097331,
            e134: -0.5829919153078112,
            e234: -0.34031401691270075,
        };
        let r = lib::motor_on_line(a0, a1);
        check(
            "motor_on_line",
            "e012",
            r.e012,
            0.00132627263217,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e013",
            r.e013,
            0.6412682236662,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e014",
            r.e014,
            -0.4435317628833,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e023",
            r.e023,
            -0.7611825371105,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e024",
            r.e024,
            -0.3447259014055,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e034",
            r.e034,
            -1.76032185754,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e123",
            r.e123,
            1.300128131854,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e124",
            r.e124,
            2.027072620097,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e134",
            r.e134,
            -0.5829919153078,
            2.027072620097,
        );
        check(
            "motor_on_line",
            "e234",
            r.e234,
            -0.3403140169127,
            2.027072620097,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.23020111685422603,
            e02: -0.5633366412662848,
            e03: -1.1604040111633844,
            e04: -1.470687672864796,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: 0.26844199237911537,
            e013: -0.5719002049142673,
            e014: -0.15239041755916144,
            e023: 0.822693227716357,
            e024: -1.5908316457720515,
            e034: 0.799121104934731,
            e123: 0.6687591932401095,
            e124: 0.7781899175756744,
            e134: 1.3422083675187801,
            e234: -0.25461841599360785,
        };
        let r = lib::motor_on_line(a0, a1);
        check(
            "motor_on_line",
            "e012",
            r.e012,
            -3.57256834615,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e013",
            r.e013,
            -3.766365690494,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e014",
            r.e014,
            3.839383318281,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e023",
            r.e023,
            1.879519785469,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e024",
            r.e024,
            -1.823471731941,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e034",
            r.e034,
            1.703948601983,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e123",
            r.e123,
            0.6687591932401,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e124",
            r.e124,
            0.7781899175757,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e134",
            r.e134,
            1.342208367519,
            3.839383318281,
        );
        check(
            "motor_on_line",
            "e234",
            r.e234,
            -0.2546184159936,
            3.839383318281,
        );
    }
}

#[test]
fn motor_on_point_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -2.1290196252930653,
            e0124: -1.2286453750778865,
            e0134: 2.3759357782288077,
            e0234: -0.4209020599173068,
            e1234: -1.623302853555988,
        };
        let r = lib::motor_on_point(a0, a1);
        check(
            "motor_on_point",
            "e0123",
            r.e0123,
            -2.129019625293,
            2.375935778229,
        );
        check(
            "motor_on_point",
            "e0124",
            r.e0124,
            -1.228645375078,
            2.375935778229,
        );
        check(
            "motor_on_point",
            "e0134",
            r.e0134,
            2.375935778229,
            2.375935778229,
        );
        check(
            "motor_on_point",
            "e0234",
            r.e0234,
            -0.4209020599173,
            2.375935778229,
        );
        check(
            "motor_on_point",
            "e1234",
            r.e1234,
            -1.623302853556,
            2.375935778229,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: -0.044091228541283514,
            e02: 0.09250514702324703,
            e03: 0.6692872701019664,
            e04: 1.0885711707176284,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.1069156852021119,
            e0124: -1.3682707695931846,
            e0134: 0.6867014155623973,
            e0234: -0.645400988212808,
            e1234: -0.19187045406161551,
        };
        let r = lib::motor_on_point(a0, a1);
        check(
            "motor_on_point",
            "e0123",
            r.e0123,
            0.3108136044058,
            1.625103674417,
        );
        check(
            "motor_on_point",
            "e0124",
            r.e0124,
            -1.625103674417,
            1.625103674417,
        );
        check(
            "motor_on_point",
            "e0134",
            r.e0134,
            0.7221994246872,
            1.625103674417,
        );
        check(
            "motor_on_point",
            "e0234",
            r.e0234,
            -0.6284813801321,
            1.625103674417,
        );
        check(
            "motor_on_point",
            "e1234",
            r.e1234,
            -0.1918704540616,
            1.625103674417,
        );
    }
}

#[test]
fn motor_on_direction_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.3697567711875138,
            e0124: 1.0905043699615449,
            e0134: 2.4352984106085835,
            e0234: 0.2872532772606928,
        };
        let r = lib::motor_on_direction(a0, a1);
        check(
            "motor_on_direction",
            "e0123",
            r.e0123,
            0.3697567711875,
            2.435298410609,
        );
        check(
            "motor_on_direction",
            "e0124",
            r.e0124,
            1.090504369962,
            2.435298410609,
        );
        check(
            "motor_on_direction",
            "e0134",
            r.e0134,
            2.435298410609,
            2.435298410609,
        );
        check(
            "motor_on_direction",
            "e0234",
            r.e0234,
            0.2872532772607,
            2.435298410609,
        );
    }
    {
        let a0 = lib::Motor {
            s: 1.0,
            e01: 1.2487567142583205,
            e02: 0.41681059929104725,
            e03: -0.7384373093023561,
            e04: -2.0870192880825655,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.6649825713508726,
            e0124: 0.1790956740286819,
            e0134: -0.8253089137860791,
            e0234: 0.1411291738302599,
        };
        let r = lib::motor_on_direction(a0, a1);
        check("motor_on_direction", "e0123", r.e0123, 0.6649825713509, 1.0);
        check("motor_on_direction", "e0124", r.e0124, 0.1790956740287, 1.0);
        check(
            "motor_on_direction",
            "e0134",
            r.e0134,
            -0.8253089137861,
            1.0,
        );
        check("motor_on_direction", "e0234", r.e0234, 0.1411291738303, 1.0);
    }
}

#[test]
fn rotor_on_hyperplane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: 2.1759738830967135,
            e1: -1.2352563281759046,
            e2: 0.12270754637719823,
            e3: -0.5848950581281889,
            e4: -1.0821842838254558,
        };
        let r = lib::rotor_on_hyperplane(a0, a1);
        check(
            "rotor_on_hyperplane",
            "e0",
            r.e0,
            2.175973883097,
            2.175973883097,
        );
        check(
            "rotor_on_hyperplane",
            "e1",
            r.e1,
            -1.235256328176,
            2.175973883097,
        );
        check(
            "rotor_on_hyperplane",
            "e2",
            r.e2,
            0.1227075463772,
            2.175973883097,
        );
        check(
            "rotor_on_hyperplane",
            "e3",
            r.e3,
            -0.5848950581282,
            2.175973883097,
        );
        check(
            "rotor_on_hyperplane",
            "e4",
            r.e4,
            -1.082184283825,
            2.175973883097,
        );
    }
    {
        let a0 = lib::Rotor {
            s: -0.4850069351826515,
            e12: 0.46772618578045483,
            e13: 0.10987743360310388,
            e14: 0.30643088584323686,
            e23: -0.22454203926556326,
            e24: 0.5745062716260353,
            e34: 0.03108552713357554,
            e1234: 0.2420426743650135,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::rotor_on_hyperplane(a0, a1);
        check("rotor_on_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("rotor_on_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("rotor_on_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("rotor_on_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("rotor_on_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_plane_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.8084667897249178,
            e02: 0.5068801871482456,
            e03: -1.006414255835276,
            e04: 1.4249510217478099,
            e12: -0.24086885386254617,
            e13: 1.2547269413879658,
            e14: -0.010704990368338411,
            e23: 0.6250463762466698,
            e24: 0.744499225375862,
            e34: 0.99350471628552,
        };
        let r = lib::rotor_on_plane(a0, a1);
        check(
            "rotor_on_plane",
            "e01",
            r.e01,
            0.8084667897249,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e02",
            r.e02,
            0.5068801871482,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e03",
            r.e03,
            -1.006414255835,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e04",
            r.e04,
            1.424951021748,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e12",
            r.e12,
            -0.2408688538625,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e13",
            r.e13,
            1.254726941388,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e14",
            r.e14,
            -0.01070499036834,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e23",
            r.e23,
            0.6250463762467,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e24",
            r.e24,
            0.7444992253759,
            1.424951021748,
        );
        check(
            "rotor_on_plane",
            "e34",
            r.e34,
            0.9935047162855,
            1.424951021748,
        );
    }
    {
        let a0 = lib::Rotor {
            s: 0.8228864246345113,
            e12: 0.3345031768491479,
            e13: -0.14360013335303867,
            e14: -0.08712804184766929,
            e23: 0.4167021710804131,
            e24: 0.08942377353323866,
            e34: 0.028890519826476717,
            e1234: -0.01677170423482681,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::rotor_on_plane(a0, a1);
        check("rotor_on_plane", "e01", r.e01, 0.0, 1.0);
        check("rotor_on_plane", "e02", r.e02, 0.0, 1.0);
        check("rotor_on_plane", "e03", r.e03, 0.0, 1.0);
        check("rotor_on_plane", "e04", r.e04, 0.0, 1.0);
        check("rotor_on_plane", "e12", r.e12, 0.0, 1.0);
        check("rotor_on_plane", "e13", r.e13, 0.0, 1.0);
        check("rotor_on_plane", "e14", r.e14, 0.0, 1.0);
        check("rotor_on_plane", "e23", r.e23, 0.0, 1.0);
        check("rotor_on_plane", "e24", r.e24, 0.0, 1.0);
        check("rotor_on_plane", "e34", r.e34, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_line_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Line {
            e012: -2.3583637190710562,
            e013: -0.028927794723354112,
            e014: -0.377184676330832,
            e023: -3.403571090843408,
            e024: -0.09181484158108456,
            e034: -0.48441470454524826,
            e123: 0.9574566330172624,
            e124: 0.8469302256577665,
            e134: -0.24438787425901679,
            e234: 1.2150813215129772,
        };
        let r = lib::rotor_on_line(a0, a1);
        check(
            "rotor_on_line",
            "e012",
            r.e012,
            -2.358363719071,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e013",
            r.e013,
            -0.02892779472335,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e014",
            r.e014,
            -0.3771846763308,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e023",
            r.e023,
            -3.403571090843,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e024",
            r.e024,
            -0.09181484158108,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e034",
            r.e034,
            -0.4844147045452,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e123",
            r.e123,
            0.9574566330173,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e124",
            r.e124,
            0.8469302256578,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e134",
            r.e134,
            -0.244387874259,
            3.403571090843,
        );
        check(
            "rotor_on_line",
            "e234",
            r.e234,
            1.215081321513,
            3.403571090843,
        );
    }
    {
        let a0 = lib::Rotor {
            s: 0.18429886876631713,
            e12: -0.29164549148309166,
            e13: -0.8179033181212041,
            e14: 0.019786795212890826,
            e23: 0.379279095646548,
            e24: -0.07868272312841877,
            e34: -0.23841308011808393,
            e1234: 0.0688119112204614,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::rotor_on_line(a0, a1);
        check("rotor_on_line", "e012", r.e012, 0.0, 1.0);
        check("rotor_on_line", "e013", r.e013, 0.0, 1.0);
        check("rotor_on_line", "e014", r.e014, 0.0, 1.0);
        check("rotor_on_line", "e023", r.e023, 0.0, 1.0);
        check("rotor_on_line", "e024", r.e024, 0.0, 1.0);
        check("rotor_on_line", "e034", r.e034, 0.0, 1.0);
        check("rotor_on_line", "e123", r.e123, 0.0, 1.0);
        check("rotor_on_line", "e124", r.e124, 0.0, 1.0);
        check("rotor_on_line", "e134", r.e134, 0.0, 1.0);
        check("rotor_on_line", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_point_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Point {
            e0123: -0.06905380839084384,
            e0124: -1.280654004795304,
            e0134: 0.5713572255076251,
            e0234: 0.08293430980927578,
            e1234: 0.2651698101226997,
        };
        let r = lib::rotor_on_point(a0, a1);
        check(
            "rotor_on_point",
            "e0123",
            r.e0123,
            -0.06905380839084,
            1.280654004795,
        );
        check(
            "rotor_on_point",
            "e0124",
            r.e0124,
            -1.280654004795,
            1.280654004795,
        );
        check(
            "rotor_on_point",
            "e0134",
            r.e0134,
            0.5713572255076,
            1.280654004795,
        );
        check(
            "rotor_on_point",
            "e0234",
            r.e0234,
            0.08293430980928,
            1.280654004795,
        );
        check(
            "rotor_on_point",
            "e1234",
            r.e1234,
            0.2651698101227,
            1.280654004795,
        );
    }
    {
        let a0 = lib::Rotor {
            s: -0.25342255777195866,
            e12: -0.03924744237548425,
            e13: 0.1952326091857547,
            e14: 0.04886983365950562,
            e23: -0.11433024753768206,
            e24: 0.645908293222707,
            e34: -0.5202697998351684,
            e1234: 0.4390706318708772,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::rotor_on_point(a0, a1);
        check("rotor_on_point", "e0123", r.e0123, 0.0, 1.0);
        check("rotor_on_point", "e0124", r.e0124, 0.0, 1.0);
        check("rotor_on_point", "e0134", r.e0134, 0.0, 1.0);
        check("rotor_on_point", "e0234", r.e0234, 0.0, 1.0);
        check("rotor_on_point", "e1234", r.e1234, 0.0, 1.0);
    }
}

#[test]
fn rotor_on_direction_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 1.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let a1 = lib::Direction {
            e0123: 0.5047937834724873,
            e0124: -0.777679877898456,
            e0134: -0.3329487008409088,
            e0234: 2.4411380911889102,
        };
        let r = lib::rotor_on_direction(a0, a1);
        check(
            "rotor_on_direction",
            "e0123",
            r.e0123,
            0.5047937834725,
            2.441138091189,
        );
        check(
            "rotor_on_direction",
            "e0124",
            r.e0124,
            -0.7776798778985,
            2.441138091189,
        );
        check(
            "rotor_on_direction",
            "e0134",
            r.e0134,
            -0.3329487008409,
            2.441138091189,
        );
        check(
            "rotor_on_direction",
            "e0234",
            r.e0234,
            2.441138091189,
            2.441138091189,
        );
    }
    {
        let a0 = lib::Rotor {
            s: -0.39277581338009626,
            e12: -0.13600567393199187,
            e13: 0.31695297662817545,
            e14: -0.5123837650120956,
            e23: -0.39252186731818395,
            e24: -0.02404909348020079,
            e34: -0.062016807287585254,
            e1234: -0.5529334909680881,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::rotor_on_direction(a0, a1);
        check("rotor_on_direction", "e0123", r.e0123, 0.0, 1.0);
        check("rotor_on_direction", "e0124", r.e0124, 0.0, 1.0);
        check("rotor_on_direction", "e0134", r.e0134, 0.0, 1.0);
        check("rotor_on_direction", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn translator_on_hyperplane_matches_reference() {
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
        };
        let a1 = lib::Hyperplane {
            e0: -0.07981106936407611,
            e1: 0.9275213022500929,
            e2: 0.25268279075328665,
            e3: -0.3238111303681178,
            e4: 0.09931597871494177,
        };
        let r = lib::translator_on_hyperplane(a0, a1);
        check(
            "translator_on_hyperplane",
            "e0",
            r.e0,
            -0.07981106936408,
            1.0,
        );
        check("translator_on_hyperplane", "e1", r.e1, 0.9275213022501, 1.0);
        check("translator_on_hyperplane", "e2", r.e2, 0.2526827907533, 1.0);
        check(
            "translator_on_hyperplane",
            "e3",
            r.e3,
            -0.3238111303681,
            1.0,
        );
        check(
            "translator_on_hyperplane",
            "e4",
            r.e4,
            0.09931597871494,
            1.0,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -0.4711934606563467,
            e02: -0.22149007690399145,
            e03: -1.1880181392908609,
            e04: 1.0841855980035475,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::translator_on_hyperplane(a0, a1);
        check("translator_on_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("translator_on_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("translator_on_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("translator_on_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("translator_on_hyperplane", "e4", r.e4, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Plane {
            e01: 0.8826861552045163,
            e02: -0.1259639486151373,
            e03: -0.26014684107857927,
            e04: -0.7019390347664132,
            e12: -0.18327278698526372,
            e13: 0.7515863882926368,
            e14: 1.2520119364062212,
            e23: 0.2786984212629452,
            e24: -1.0922337402837785,
            e34: 1.1908697830832862,
        };
        let r = lib::translator_on_plane(a0, a1);
        check(
            "translator_on_plane",
            "e01",
            r.e01,
            0.8826861552045,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e02",
            r.e02,
            -0.1259639486151,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e03",
            r.e03,
            -0.2601468410786,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e04",
            r.e04,
            -0.7019390347664,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e12",
            r.e12,
            -0.1832727869853,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e13",
            r.e13,
            0.7515863882926,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e14",
            r.e14,
            1.252011936406,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e23",
            r.e23,
            0.2786984212629,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e24",
            r.e24,
            -1.092233740284,
            1.252011936406,
        );
        check(
            "translator_on_plane",
            "e34",
            r.e34,
            1.190869783083,
            1.252011936406,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 0.7463278998867023,
            e02: 0.41356050620019724,
            e03: -1.2522695007205542,
            e04: -0.3561796553293321,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::translator_on_plane(a0, a1);
        check("translator_on_plane", "e01", r.e01, 0.0, 1.0);
        check("translator_on_plane", "e02", r.e02, 0.0, 1.0);
        check("translator_on_plane", "e03", r.e03, 0.0, 1.0);
        check("translator_on_plane", "e04", r.e04, 0.0, 1.0);
        check("translator_on_plane", "e12", r.e12, 0.0, 1.0);
        check("translator_on_plane", "e13", r.e13, 0.0, 1.0);
        check("translator_on_plane", "e14", r.e14, 0.0, 1.0);
        check("translator_on_plane", "e23", r.e23, 0.0, 1.0);
        check("translator_on_plane", "e24", r.e24, 0.0, 1.0);
        check("translator_on_plane", "e34", r.e34, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Line {
            e012: -0.05979771025868859,
            e013: 1.2522183300570753,
            e014: -0.13729468835084588,
            e023: -0.5670383483153145,
            e024: 0.1948975114132183,
            e034: 1.1255739306247872,
            e123: -0.25822589067065826,
            e124: 0.08280425069607565,
            e134: -1.0321909615227571,
            e234: 0.09378155674713447,
        };
        let r = lib::translator_on_line(a0, a1);
        check(
            "translator_on_line",
            "e012",
            r.e012,
            -0.05979771025869,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e013",
            r.e013,
            1.252218330057,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e014",
            r.e014,
            -0.1372946883508,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e023",
            r.e023,
            -0.5670383483153,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e024",
            r.e024,
            0.1948975114132,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e034",
            r.e034,
            1.125573930625,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e123",
            r.e123,
            -0.2582258906707,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e124",
            r.e124,
            0.08280425069608,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e134",
            r.e134,
            -1.032190961523,
            1.252218330057,
        );
        check(
            "translator_on_line",
            "e234",
            r.e234,
            0.09378155674713,
            1.252218330057,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: 1.820177011474455,
            e02: -1.110508210371185,
            e03: 1.5588691110189217,
            e04: -0.4087361279829842,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::translator_on_line(a0, a1);
        check("translator_on_line", "e012", r.e012, 0.0, 1.0);
        check("translator_on_line", "e013", r.e013, 0.0, 1.0);
        check("translator_on_line", "e014", r.e014, 0.0, 1.0);
        check("translator_on_line", "e023", r.e023, 0.0, 1.0);
        check("translator_on_line", "e024", r.e024, 0.0, 1.0);
        check("translator_on_line", "e034", r.e034, 0.0, 1.0);
        check("translator_on_line", "e123", r.e123, 0.0, 1.0);
        check("translator_on_line", "e124", r.e124, 0.0, 1.0);
        check("translator_on_line", "e134", r.e134, 0.0, 1.0);
        check("translator_on_line", "e234", r.e234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Point {
            e0123: -1.2632345803797211,
            e0124: -0.7770220785864134,
            e0134: -0.21884510389657985,
            e0234: 0.5485445489479286,
            e1234: -2.7430951892390247,
        };
        let r = lib::translator_on_point(a0, a1);
        check(
            "translator_on_point",
            "e0123",
            r.e0123,
            -1.26323458038,
            2.743095189239,
        );
        check(
            "translator_on_point",
            "e0124",
            r.e0124,
            -0.7770220785864,
            2.743095189239,
        );
        check(
            "translator_on_point",
            "e0134",
            r.e0134,
            -0.2188451038966,
            2.743095189239,
        );
        check(
            "translator_on_point",
            "e0234",
            r.e0234,
            0.5485445489479,
            2.743095189239,
        );
        check(
            "translator_on_point",
            "e1234",
            r.e1234,
            -2.743095189239,
            2.743095189239,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -0.08971913033912979,
            e02: 0.7645057748216035,
            e03: 0.5416132044255559,
            e04: -1.5763589055253342,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::translator_on_point(a0, a1);
        check("translator_on_point", "e0123", r.e0123, 0.0, 1.0);
        check("translator_on_point", "e0124", r.e0124, 0.0, 1.0);
        check("translator_on_point", "e0134", r.e0134, 0.0, 1.0);
        check("translator_on_point", "e0234", r.e0234, 0.0, 1.0);
        check("translator_on_point", "e1234", r.e1234, 0.0, 1.0);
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
            e04: 0.0,
        };
        let a1 = lib::Direction {
            e0123: -1.027889352318113,
            e0124: 1.5887667151074671,
            e0134: -0.23958378617383763,
            e0234: 0.9631725773449242,
        };
        let r = lib::translator_on_direction(a0, a1);
        check(
            "translator_on_direction",
            "e0123",
            r.e0123,
            -1.027889352318,
            1.588766715107,
        );
        check(
            "translator_on_direction",
            "e0124",
            r.e0124,
            1.588766715107,
            1.588766715107,
        );
        check(
            "translator_on_direction",
            "e0134",
            r.e0134,
            -0.2395837861738,
            1.588766715107,
        );
        check(
            "translator_on_direction",
            "e0234",
            r.e0234,
            0.9631725773449,
            1.588766715107,
        );
    }
    {
        let a0 = lib::Translator {
            s: 1.0,
            e01: -1.035590382995898,
            e02: -0.5968683302268676,
            e03: 0.5814054438095418,
            e04: 0.6658945224692836,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::translator_on_direction(a0, a1);
        check("translator_on_direction", "e0123", r.e0123, 0.0, 1.0);
        check("translator_on_direction", "e0124", r.e0124, 0.0, 1.0);
        check("translator_on_direction", "e0134", r.e0134, 0.0, 1.0);
        check("translator_on_direction", "e0234", r.e0234, 0.0, 1.0);
    }
}

#[test]
fn hyperplane_on_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: -0.21708234550678643,
            e1: 0.207084038022822,
            e2: 0.8275756193281331,
            e3: 0.5209186488467644,
            e4: -0.029640458388508113,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::hyperplane_on_hyperplane(a0, a1);
        check("hyperplane_on_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("hyperplane_on_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("hyperplane_on_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("hyperplane_on_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("hyperplane_on_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.23941730040667972,
            e1: -0.6565709194969283,
            e2: 0.418242088846187,
            e3: 0.5537735728792917,
            e4: -0.29550467469913244,
        };
        let a1 = lib::Hyperplane {
            e0: -1.333825203654086,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::hyperplane_on_hyperplane(a0, a1);
        check(
            "hyperplane_on_hyperplane",
            "e0",
            r.e0,
            -1.333825203654,
            1.333825203654,
        );
        check("hyperplane_on_hyperplane", "e1", r.e1, 0.0, 1.333825203654);
        check("hyperplane_on_hyperplane", "e2", r.e2, 0.0, 1.333825203654);
        check("hyperplane_on_hyperplane", "e3", r.e3, 0.0, 1.333825203654);
        check("hyperplane_on_hyperplane", "e4", r.e4, 0.0, 1.333825203654);
    }
}

#[test]
fn hyperplane_on_plane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.22337782664451925,
            e1: 0.39975003453858454,
            e2: -0.20734879114988847,
            e3: 0.8795670065821763,
            e4: -0.15351960665384123,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::hyperplane_on_plane(a0, a1);
        check("hyperplane_on_plane", "e01", r.e01, 0.0, 1.0);
        check("hyperplane_on_plane", "e02", r.e02, 0.0, 1.0);
        check("hyperplane_on_plane", "e03", r.e03, 0.0, 1.0);
        check("hyperplane_on_plane", "e04", r.e04, 0.0, 1.0);
        check("hyperplane_on_plane", "e12", r.e12, 0.0, 1.0);
        check("hyperplane_on_plane", "e13", r.e13, 0.0, 1.0);
        check("hyperplane_on_plane", "e14", r.e14, 0.0, 1.0);
        check("hyperplane_on_plane", "e23", r.e23, 0.0, 1.0);
        check("hyperplane_on_plane", "e24", r.e24, 0.0, 1.0);
        check("hyperplane_on_plane", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.4711496622212663,
            e1: 0.541831173259997,
            e2: 0.7050615335669105,
            e3: -0.40412174765371944,
            e4: 0.21445938226450978,
        };
        let a1 = lib::Plane {
            e01: 0.17827107448460477,
            e02: -0.7835523535822426,
            e03: -0.629185264022276,
            e04: 0.6511313458032773,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::hyperplane_on_plane(a0, a1);
        check("hyperplane_on_plane", "e01", r.e01, 0.2454051747923, 1.0);
        check("hyperplane_on_plane", "e02", r.e02, -0.6961936447195, 1.0);
        check("hyperplane_on_plane", "e03", r.e03, -0.6792568569509, 1.0);
        check("hyperplane_on_plane", "e04", r.e04, 0.6777033453327, 1.0);
        check("hyperplane_on_plane", "e12", r.e12, 0.0, 1.0);
        check("hyperplane_on_plane", "e13", r.e13, 0.0, 1.0);
        check("hyperplane_on_plane", "e14", r.e14, 0.0, 1.0);
        check("hyperplane_on_plane", "e23", r.e23, 0.0, 1.0);
        check("hyperplane_on_plane", "e24", r.e24, 0.0, 1.0);
        check("hyperplane_on_plane", "e34", r.e34, 0.0, 1.0);
    }
}

#[test]
fn hyperplane_on_line_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: -0.1542875992416266,
            e1: -0.128246692909435,
            e2: 0.273808952217594,
            e3: 0.43413789258592317,
            e4: -0.8485904392958654,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::hyperplane_on_line(a0, a1);
        check("hyperplane_on_line", "e012", r.e012, 0.0, 1.0);
        check("hyperplane_on_line", "e013", r.e013, 0.0, 1.0);
        check("hyperplane_on_line", "e014", r.e014, 0.0, 1.0);
        check("hyperplane_on_line", "e023", r.e023, 0.0, 1.0);
        check("hyperplane_on_line", "e024", r.e024, 0.0, 1.0);
        check("hyperplane_on_line", "e034", r.e034, 0.0, 1.0);
        check("hyperplane_on_line", "e123", r.e123, 0.0, 1.0);
        check("hyperplane_on_line", "e124", r.e124, 0.0, 1.0);
        check("hyperplane_on_line", "e134", r.e134, 0.0, 1.0);
        check("hyperplane_on_line", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.7978955117011693,
            e1: 0.3692557135797408,
            e2: -0.37209430994848286,
            e3: -0.34496135555386637,
            e4: 0.7785869929989312,
        };
        let a1 = lib::Line {
            e012: 0.28555680196389416,
            e013: -0.16912113275699553,
            e014: -0.7527079134533402,
            e023: 0.5023133536859588,
            e024: 0.36712313987530026,
            e034: -0.6327444246910613,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::hyperplane_on_line(a0, a1);
        check("hyperplane_on_line", "e012", r.e012, -0.1809761978031, 1.0);
        check("hyperplane_on_line", "e013", r.e013, -0.7861784072685, 1.0);
        check("hyperplane_on_line", "e014", r.e014, 0.3794322497686, 1.0);
        check("hyperplane_on_line", "e023", r.e023, 0.6882756617086, 1.0);
        check("hyperplane_on_line", "e024", r.e024, 0.2099789570186, 1.0);
        check("hyperplane_on_line", "e034", r.e034, -0.3893137635467, 1.0);
        check("hyperplane_on_line", "e123", r.e123, 0.0, 1.0);
        check("hyperplane_on_line", "e124", r.e124, 0.0, 1.0);
        check("hyperplane_on_line", "e134", r.e134, 0.0, 1.0);
        check("hyperplane_on_line", "e234", r.e234, 0.0, 1.0);
    }
}

#[test]
fn hyperplane_on_point_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: -0.9402057907582665,
            e1: 0.9538692379260303,
            e2: 0.14670968755678213,
            e3: -0.23661065285089686,
            e4: 0.11236166371533415,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::hyperplane_on_point(a0, a1);
        check("hyperplane_on_point", "e0123", r.e0123, 0.0, 1.0);
        check("hyperplane_on_point", "e0124", r.e0124, 0.0, 1.0);
        check("hyperplane_on_point", "e0134", r.e0134, 0.0, 1.0);
        check("hyperplane_on_point", "e0234", r.e0234, 0.0, 1.0);
        check("hyperplane_on_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.14924318830525168,
            e1: -0.45882722552154664,
            e2: 0.6783313068695468,
            e3: 0.13258247151423336,
            e4: -0.5583601915323388,
        };
        let a1 = lib::Point {
            e0123: -0.5605372715169212,
            e0124: -2.1187755304112725,
            e0134: -1.3098758343287622,
            e0234: -0.6071356621613874,
            e1234: 0.0,
        };
        let r = lib::hyperplane_on_point(a0, a1);
        check(
            "hyperplane_on_point",
            "e0123",
            r.e0123,
            1.200648054351,
            2.270769656995,
        );
        check(
            "hyperplane_on_point",
            "e0124",
            r.e0124,
            2.270769656995,
            2.270769656995,
        );
        check(
            "hyperplane_on_point",
            "e0134",
            r.e0134,
            0.5322287340413,
            2.270769656995,
        );
        check(
            "hyperplane_on_point",
            "e0234",
            r.e0234,
            0.08113065863824,
            2.270769656995,
        );
        check("hyperplane_on_point", "e1234", r.e1234, 0.0, 2.270769656995);
    }
}

#[test]
fn hyperplane_on_direction_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: -0.14283903018137567,
            e1: 0.30127547486705575,
            e2: 0.3976854624348868,
            e3: -0.7141608085029598,
            e4: -0.49097219963046695,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::hyperplane_on_direction(a0, a1);
        check("hyperplane_on_direction", "e0123", r.e0123, 0.0, 1.0);
        check("hyperplane_on_direction", "e0124", r.e0124, 0.0, 1.0);
        check("hyperplane_on_direction", "e0134", r.e0134, 0.0, 1.0);
        check("hyperplane_on_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 132.5286920041378,
            e1: -0.4743380505965763,
            e2: -0.15928581445807932,
            e3: 0.8000412235226475,
            e4: -0.3310067729413576,
        };
        let a1 = lib::Direction {
            e0123: 24.90168701018812,
            e0124: 304.6830687413741,
            e0134: 1139.855492311194,
            e0234: 1360.0677170829442,
        };
        let r = lib::hyperplane_on_direction(a0, a1);
        check(
            "hyperplane_on_direction",
            "e0123",
            r.e0123,
            -164.9621829201,
            1207.254868965,
        );
        check(
            "hyperplane_on_direction",
            "e0124",
            r.e0124,
            -643.208379022,
            1207.254868965,
        );
        check(
            "hyperplane_on_direction",
            "e0134",
            r.e0134,
            -1207.254868965,
            1207.254868965,
        );
        check(
            "hyperplane_on_direction",
            "e0234",
            r.e0234,
            -1159.3587648,
            1207.254868965,
        );
    }
}

#[test]
fn point_on_hyperplane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.3007838107334878,
            e0124: 0.3502232586610103,
            e0134: 0.9510190448691006,
            e0234: -0.7396888659154028,
            e1234: 1.0,
        };
        let a1 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::point_on_hyperplane(a0, a1);
        check("point_on_hyperplane", "e0", r.e0, 0.0, 1.0);
        check("point_on_hyperplane", "e1", r.e1, 0.0, 1.0);
        check("point_on_hyperplane", "e2", r.e2, 0.0, 1.0);
        check("point_on_hyperplane", "e3", r.e3, 0.0, 1.0);
        check("point_on_hyperplane", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.0244358540378573,
            e0124: 0.19299528389892923,
            e0134: -0.6950096388787967,
            e0234: -0.36129759675760137,
            e1234: 1.0,
        };
        let a1 = lib::Hyperplane {
            e0: 1.3045873977687295,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::point_on_hyperplane(a0, a1);
        check(
            "point_on_hyperplane",
            "e0",
            r.e0,
            1.304587397769,
            1.304587397769,
        );
        check("point_on_hyperplane", "e1", r.e1, 0.0, 1.304587397769);
        check("point_on_hyperplane", "e2", r.e2, 0.0, 1.304587397769);
        check("point_on_hyperplane", "e3", r.e3, 0.0, 1.304587397769);
        check("point_on_hyperplane", "e4", r.e4, 0.0, 1.304587397769);
    }
}

#[test]
fn point_on_plane_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: -0.5507514341574524,
            e0124: -1.3968149741290319,
            e0134: 1.025716703925345,
            e0234: 1.3342098361335801,
            e1234: 1.0,
        };
        let a1 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::point_on_plane(a0, a1);
        check("point_on_plane", "e01", r.e01, 0.0, 1.0);
        check("point_on_plane", "e02", r.e02, 0.0, 1.0);
        check("point_on_plane", "e03", r.e03, 0.0, 1.0);
        check("point_on_plane", "e04", r.e04, 0.0, 1.0);
        check("point_on_plane", "e12", r.e12, 0.0, 1.0);
        check("point_on_plane", "e13", r.e13, 0.0, 1.0);
        check("point_on_plane", "e14", r.e14, 0.0, 1.0);
        check("point_on_plane", "e23", r.e23, 0.0, 1.0);
        check("point_on_plane", "e24", r.e24, 0.0, 1.0);
        check("point_on_plane", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.0143606020700515,
            e0124: 0.53114899177366,
            e0134: -0.4647079944764606,
            e0234: 1.0283545444100106,
            e1234: 1.0,
        };
        let a1 = lib::Plane {
            e01: -0.12888102120905595,
            e02: -0.9798443770270912,
            e03: 0.6798164145871926,
            e04: -1.434984558307514,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::point_on_plane(a0, a1);
        check(
            "point_on_plane",
            "e01",
            r.e01,
            0.1288810212091,
            1.434984558308,
        );
        check(
            "point_on_plane",
            "e02",
            r.e02,
            0.9798443770271,
            1.434984558308,
        );
        check(
            "point_on_plane",
            "e03",
            r.e03,
            -0.6798164145872,
            1.434984558308,
        );
        check(
            "point_on_plane",
            "e04",
            r.e04,
            1.434984558308,
            1.434984558308,
        );
        check("point_on_plane", "e12", r.e12, 0.0, 1.434984558308);
        check("point_on_plane", "e13", r.e13, 0.0, 1.434984558308);
        check("point_on_plane", "e14", r.e14, 0.0, 1.434984558308);
        check("point_on_plane", "e23", r.e23, 0.0, 1.434984558308);
        check("point_on_plane", "e24", r.e24, 0.0, 1.434984558308);
        check("point_on_plane", "e34", r.e34, 0.0, 1.434984558308);
    }
}

#[test]
fn point_on_line_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: -1.1724081407134233,
            e0124: -0.9185778869107654,
            e0134: 0.4346011561992976,
            e0234: 0.7626823755767167,
            e1234: 1.0,
        };
        let a1 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::point_on_line(a0, a1);
        check("point_on_line", "e012", r.e012, 0.0, 1.0);
        check("point_on_line", "e013", r.e013, 0.0, 1.0);
        check("point_on_line", "e014", r.e014, 0.0, 1.0);
        check("point_on_line", "e023", r.e023, 0.0, 1.0);
        check("point_on_line", "e024", r.e024, 0.0, 1.0);
        check("point_on_line", "e034", r.e034, 0.0, 1.0);
        check("point_on_line", "e123", r.e123, 0.0, 1.0);
        check("point_on_line", "e124", r.e124, 0.0, 1.0);
        check("point_on_line", "e134", r.e134, 0.0, 1.0);
        check("point_on_line", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.8123709165032107,
            e0124: -1.3617493625574304,
            e0134: -0.6150208167211315,
            e0234: 0.8402117668426736,
            e1234: 1.0,
        };
        let a1 = lib::Line {
            e012: -0.29841465279138885,
            e013: 0.5692691780717731,
            e014: 1.0961830694444066,
            e023: -2.3774904465659765,
            e024: -0.8335005012801097,
            e034: 1.6822017121312463,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::point_on_line(a0, a1);
        check(
            "point_on_line",
            "e012",
            r.e012,
            -0.2984146527914,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e013",
            r.e013,
            0.5692691780718,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e014",
            r.e014,
            1.096183069444,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e023",
            r.e023,
            -2.377490446566,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e024",
            r.e024,
            -0.8335005012801,
            2.377490446566,
        );
        check(
            "point_on_line",
            "e034",
            r.e034,
            1.682201712131,
            2.377490446566,
        );
        check("point_on_line", "e123", r.e123, 0.0, 2.377490446566);
        check("point_on_line", "e124", r.e124, 0.0, 2.377490446566);
        check("point_on_line", "e134", r.e134, 0.0, 2.377490446566);
        check("point_on_line", "e234", r.e234, 0.0, 2.377490446566);
    }
}

#[test]
fn point_on_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: -1.5733697381558915,
            e0124: 0.2191199164905025,
            e0134: 0.7109038540341581,
            e0234: 1.3209054064016723,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::point_on_point(a0, a1);
        check("point_on_point", "e0123", r.e0123, 0.0, 1.0);
        check("point_on_point", "e0124", r.e0124, 0.0, 1.0);
        check("point_on_point", "e0134", r.e0134, 0.0, 1.0);
        check("point_on_point", "e0234", r.e0234, 0.0, 1.0);
        check("point_on_point", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.9341208005703365,
            e0124: 0.01452229134335732,
            e0134: -0.7602667708318467,
            e0234: -1.1879625051238107,
            e1234: 1.0,
        };
        let a1 = lib::Point {
            e0123: -1.6193193022702412,
            e0124: -1.8329459340100573,
            e0134: -2.6890287321920137,
            e0234: -0.53875110575373,
            e1234: 0.0,
        };
        let r = lib::point_on_point(a0, a1);
        check(
            "point_on_point",
            "e0123",
            r.e0123,
            1.61931930227,
            2.689028732192,
        );
        check(
            "point_on_point",
            "e0124",
            r.e0124,
            1.83294593401,
            2.689028732192,
        );
        check(
            "point_on_point",
            "e0134",
            r.e0134,
            2.689028732192,
            2.689028732192,
        );
        check(
            "point_on_point",
            "e0234",
            r.e0234,
            0.5387511057537,
            2.689028732192,
        );
        check("point_on_point", "e1234", r.e1234, 0.0, 2.689028732192);
    }
}

#[test]
fn point_on_direction_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.27693953353601664,
            e0124: 1.9648200643345477,
            e0134: -0.7490695243463039,
            e0234: 1.111775432600386,
            e1234: 1.0,
        };
        let a1 = lib::Direction {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
        };
        let r = lib::point_on_direction(a0, a1);
        check("point_on_direction", "e0123", r.e0123, 0.0, 1.0);
        check("point_on_direction", "e0124", r.e0124, 0.0, 1.0);
        check("point_on_direction", "e0134", r.e0134, 0.0, 1.0);
        check("point_on_direction", "e0234", r.e0234, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 1537.5330030626803,
            e0124: 1044.4327310973135,
            e0134: -7.511417664790814,
            e0234: -1472.238208292749,
            e1234: 1.0,
        };
        let a1 = lib::Direction {
            e0123: -33.529825365417274,
            e0124: -423.94904527272666,
            e0134: -419.2646992656198,
            e0234: 736.6504579694795,
        };
        let r = lib::point_on_direction(a0, a1);
        check(
            "point_on_direction",
            "e0123",
            r.e0123,
            33.52982536542,
            736.6504579695,
        );
        check(
            "point_on_direction",
            "e0124",
            r.e0124,
            423.9490452727,
            736.6504579695,
        );
        check(
            "point_on_direction",
            "e0134",
            r.e0134,
            419.2646992656,
            736.6504579695,
        );
        check(
            "point_on_direction",
            "e0234",
            r.e0234,
            -736.6504579695,
            736.6504579695,
        );
    }
}

#[test]
fn norm_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::norm_hyperplane(a0);
        check("norm_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.036325190712701835,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::norm_hyperplane(a0);
        check("norm_hyperplane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::norm_plane(a0);
        check("norm_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.05678836697522122,
            e02: 1.3009023152330101,
            e03: -1.033616029092557,
            e04: -0.24733892322373435,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::norm_plane(a0);
        check("norm_plane", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.6819733414828248,
            e013: -0.849759215067487,
            e014: 0.8284525675161448,
            e023: -0.32589625634187663,
            e024: -0.5084095090616287,
            e034: 0.263651909755868,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::norm_line(a0);
        check("norm_line", "s", r, 0.0, 1.0);
    }
}

#[test]
fn norm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::norm_point(a0);
        check("norm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: 0.9231506998853489,
            e0124: -0.2313713970563902,
            e0134: -0.5356970232426144,
            e0234: 1.3660701104613313,
            e1234: 0.0,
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
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: -589.7172769506058,
            e01: 179.10809901701384,
            e02: 626.7348099331831,
            e03: -184.9333678474556,
            e04: 1211.9960460761433,
            e12: -90.8386694595556,
            e13: -1129.1334067236726,
            e14: -1065.8870122058493,
            e23: 162.031992303433,
            e24: -296.38206786167785,
            e34: 858.5769880529234,
            e0123: 170.58058925581554,
            e0124: 914.2812233213019,
            e0134: -205.14598526174964,
            e0234: -943.2943887879422,
            e1234: 653.974202761691,
        };
        let r = lib::norm_motor(a0);
        check("norm_motor", "s", r, 2011.4693392, 2011.4693392);
    }
}

#[test]
fn norm_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: 86.82310687384226,
            e12: -373.48278264584974,
            e13: -1276.850728765209,
            e14: -582.3020161288923,
            e23: -536.5986821225283,
            e24: 657.9487833544555,
            e34: -1058.328582600627,
            e1234: 155.12225751806966,
        };
        let r = lib::norm_rotor(a0);
        check("norm_rotor", "s", r, 1995.346614766, 1995.346614766);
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
            e04: 0.0,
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
            e04: -1407.7461225500156,
        };
        let r = lib::norm_translator(a0);
        check("norm_translator", "s", r, 425.072787556, 425.072787556);
    }
}

#[test]
fn vnorm_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::vnorm_hyperplane(a0);
        check("vnorm_hyperplane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: 0.3685781040516812,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::vnorm_hyperplane(a0);
        check("vnorm_hyperplane", "s", r, 0.3685781040517, 1.0);
    }
}

#[test]
fn vnorm_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::vnorm_plane(a0);
        check("vnorm_plane", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.8223703648386615,
            e02: 1.6270727680240609,
            e03: -2.5195505635752826,
            e04: 0.49414925223156947,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::vnorm_plane(a0);
        check("vnorm_plane", "s", r, 3.148964486193, 3.148964486193);
    }
}

#[test]
fn vnorm_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -1.088441572720203,
            e013: 0.276327672296487,
            e014: -1.6484738866521131,
            e023: -0.4008749250940391,
            e024: 0.22431075730320782,
            e034: -0.5238818313733813,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::vnorm_line(a0);
        check("vnorm_line", "s", r, 2.112817168931, 2.112817168931);
    }
}

#[test]
fn vnorm_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.3818856454520125,
            e0124: -0.19868922477729462,
            e0134: 0.11671052566739444,
            e0234: 1.2603250659802476,
            e1234: 0.0,
        };
        let r = lib::vnorm_point(a0);
        check("vnorm_point", "s", r, 1.884443144244, 1.884443144244);
    }
}

#[test]
fn vnorm_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 177.3453410747958,
            e01: 507.3791906288607,
            e02: -258.0218204312891,
            e03: 1531.8861617102218,
            e04: -1310.6147760637243,
            e12: 1560.734287568733,
            e13: -652.8027239260241,
            e14: -1250.8842867693238,
            e23: -2414.4144111556875,
            e24: -1557.3204823265523,
            e34: 608.3547110090998,
            e0123: -1675.2326680053309,
            e0124: 1299.913859109473,
            e0134: 1186.877186767088,
            e0234: 683.1135439444339,
            e1234: 114.21689400306873,
        };
        let r = lib::vnorm_motor(a0);
        check("vnorm_motor", "s", r, 3280.228240538, 3280.228240538);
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
            e04: 0.0,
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
            e04: 240.0375314105942,
        };
        let r = lib::vnorm_translator(a0);
        check("vnorm_translator", "s", r, 709.1459469248, 709.1459469248);
    }
}

#[test]
fn hodge_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: 0.0,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::hodge_hyperplane(a0);
        check("hodge_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("hodge_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("hodge_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("hodge_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("hodge_hyperplane", "e1234", r.e1234, 0.0, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.41222136063501574,
            e1: 0.0,
            e2: 0.0,
            e3: 0.0,
            e4: 0.0,
        };
        let r = lib::hodge_hyperplane(a0);
        check("hodge_hyperplane", "e0123", r.e0123, 0.0, 1.0);
        check("hodge_hyperplane", "e0124", r.e0124, 0.0, 1.0);
        check("hodge_hyperplane", "e0134", r.e0134, 0.0, 1.0);
        check("hodge_hyperplane", "e0234", r.e0234, 0.0, 1.0);
        check("hodge_hyperplane", "e1234", r.e1234, -0.412221360635, 1.0);
    }
}

#[test]
fn hodge_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::hodge_plane(a0);
        check("hodge_plane", "e012", r.e012, 0.0, 1.0);
        check("hodge_plane", "e013", r.e013, 0.0, 1.0);
        check("hodge_plane", "e014", r.e014, 0.0, 1.0);
        check("hodge_plane", "e023", r.e023, 0.0, 1.0);
        check("hodge_plane", "e024", r.e024, 0.0, 1.0);
        check("hodge_plane", "e034", r.e034, 0.0, 1.0);
        check("hodge_plane", "e123", r.e123, 0.0, 1.0);
        check("hodge_plane", "e124", r.e124, 0.0, 1.0);
        check("hodge_plane", "e134", r.e134, 0.0, 1.0);
        check("hodge_plane", "e234", r.e234, 0.0, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: 0.6897256023854529,
            e02: -1.0676102701768837,
            e03: -1.508983688489598,
            e04: -1.4498683504125494,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
        };
        let r = lib::hodge_plane(a0);
        check("hodge_plane", "e012", r.e012, 0.0, 1.50898368849);
        check("hodge_plane", "e013", r.e013, 0.0, 1.50898368849);
        check("hodge_plane", "e014", r.e014, 0.0, 1.50898368849);
        check("hodge_plane", "e023", r.e023, 0.0, 1.50898368849);
        check("hodge_plane", "e024", r.e024, 0.0, 1.50898368849);
        check("hodge_plane", "e034", r.e034, 0.0, 1.50898368849);
        check("hodge_plane", "e123", r.e123, 1.449868350413, 1.50898368849);
        check("hodge_plane", "e124", r.e124, -1.50898368849, 1.50898368849);
        check("hodge_plane", "e134", r.e134, 1.067610270177, 1.50898368849);
        check(
            "hodge_plane",
            "e234",
            r.e234,
            0.6897256023855,
            1.50898368849,
        );
    }
}

#[test]
fn hodge_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 0.0,
            e013: 0.0,
            e014: 0.0,
            e023: 0.0,
            e024: 0.0,
            e034: 0.0,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e01", r.e01, 0.0, 1.0);
        check("hodge_line", "e02", r.e02, 0.0, 1.0);
        check("hodge_line", "e03", r.e03, 0.0, 1.0);
        check("hodge_line", "e04", r.e04, 0.0, 1.0);
        check("hodge_line", "e12", r.e12, 0.0, 1.0);
        check("hodge_line", "e13", r.e13, 0.0, 1.0);
        check("hodge_line", "e14", r.e14, 0.0, 1.0);
        check("hodge_line", "e23", r.e23, 0.0, 1.0);
        check("hodge_line", "e24", r.e24, 0.0, 1.0);
        check("hodge_line", "e34", r.e34, 0.0, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: 1.0129296109047528,
            e013: 0.5193202298837722,
            e014: 0.1918088649734825,
            e023: -1.6395313823646136,
            e024: 0.41489582152077303,
            e034: -2.0109746428055173,
            e123: 0.0,
            e124: 0.0,
            e134: 0.0,
            e234: 0.0,
        };
        let r = lib::hodge_line(a0);
        check("hodge_line", "e01", r.e01, 0.0, 2.010974642806);
        check("hodge_line", "e02", r.e02, 0.0, 2.010974642806);
        check("hodge_line", "e03", r.e03, 0.0, 2.010974642806);
        check("hodge_line", "e04", r.e04, 0.0, 2.010974642806);
        check("hodge_line", "e12", r.e12, -2.010974642806, 2.010974642806);
        check("hodge_line", "e13", r.e13, -0.4148958215208, 2.010974642806);
        check("hodge_line", "e14", r.e14, -1.639531382365, 2.010974642806);
        check("hodge_line", "e23", r.e23, 0.1918088649735, 2.010974642806);
        check("hodge_line", "e24", r.e24, -0.5193202298838, 2.010974642806);
        check("hodge_line", "e34", r.e34, 1.012929610905, 2.010974642806);
    }
}

#[test]
fn hodge_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 1.0);
        check("hodge_point", "e1", r.e1, 0.0, 1.0);
        check("hodge_point", "e2", r.e2, 0.0, 1.0);
        check("hodge_point", "e3", r.e3, 0.0, 1.0);
        check("hodge_point", "e4", r.e4, 0.0, 1.0);
    }
    {
        let a0 = lib::Point {
            e0123: -1.8779873290182159,
            e0124: 1.7906579279855321,
            e0134: -2.1139119413381096,
            e0234: -0.701292857792144,
            e1234: 0.0,
        };
        let r = lib::hodge_point(a0);
        check("hodge_point", "e0", r.e0, 0.0, 2.113911941338);
        check("hodge_point", "e1", r.e1, 0.7012928577921, 2.113911941338);
        check("hodge_point", "e2", r.e2, -2.113911941338, 2.113911941338);
        check("hodge_point", "e3", r.e3, -1.790657927986, 2.113911941338);
        check("hodge_point", "e4", r.e4, -1.877987329018, 2.113911941338);
    }
}

#[test]
fn hodge_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 0.0,
            e01: 0.0,
            e02: 0.0,
            e03: 0.0,
            e04: 0.0,
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e0123: 0.0,
            e0124: 0.0,
            e0134: 0.0,
            e0234: 0.0,
            e1234: 0.0,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "e0", r.e0, 0.0, 1.0);
        check("hodge_motor", "e1", r.e1, 0.0, 1.0);
        check("hodge_motor", "e2", r.e2, 0.0, 1.0);
        check("hodge_motor", "e3", r.e3, 0.0, 1.0);
        check("hodge_motor", "e4", r.e4, 0.0, 1.0);
        check("hodge_motor", "e012", r.e012, 0.0, 1.0);
        check("hodge_motor", "e013", r.e013, 0.0, 1.0);
        check("hodge_motor", "e014", r.e014, 0.0, 1.0);
        check("hodge_motor", "e023", r.e023, 0.0, 1.0);
        check("hodge_motor", "e024", r.e024, 0.0, 1.0);
        check("hodge_motor", "e034", r.e034, 0.0, 1.0);
        check("hodge_motor", "e123", r.e123, 0.0, 1.0);
        check("hodge_motor", "e124", r.e124, 0.0, 1.0);
        check("hodge_motor", "e134", r.e134, 0.0, 1.0);
        check("hodge_motor", "e234", r.e234, 0.0, 1.0);
        check("hodge_motor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 2177.981525473804,
            e01: -125.1932827320297,
            e02: -1001.6072106492502,
            e03: -809.1431268150541,
            e04: 349.3563005293478,
            e12: -146.6475783975458,
            e13: -1017.9113960674038,
            e14: 1886.5057027491368,
            e23: -443.3093902633011,
            e24: -946.51620266109,
            e34: -86.21789498793676,
            e0123: -1296.0570223458221,
            e0124: -436.4380476972323,
            e0134: -221.2713818544173,
            e0234: 969.4617982507755,
            e1234: 334.83646416273376,
        };
        let r = lib::hodge_motor(a0);
        check("hodge_motor", "e0", r.e0, 334.8364641627, 2177.981525474);
        check("hodge_motor", "e1", r.e1, -969.4617982508, 2177.981525474);
        check("hodge_motor", "e2", r.e2, -221.2713818544, 2177.981525474);
        check("hodge_motor", "e3", r.e3, 436.4380476972, 2177.981525474);
        check("hodge_motor", "e4", r.e4, -1296.057022346, 2177.981525474);
        check(
            "hodge_motor",
            "e012",
            r.e012,
            -86.21789498794,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e013",
            r.e013,
            946.5162026611,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e014",
            r.e014,
            -443.3093902633,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e023",
            r.e023,
            1886.505702749,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e024",
            r.e024,
            1017.911396067,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e034",
            r.e034,
            -146.6475783975,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e123",
            r.e123,
            -349.3563005293,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e124",
            r.e124,
            -809.1431268151,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e134",
            r.e134,
            1001.607210649,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e234",
            r.e234,
            -125.193282732,
            2177.981525474,
        );
        check(
            "hodge_motor",
            "e01234",
            r.e01234,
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
            e12: 0.0,
            e13: 0.0,
            e14: 0.0,
            e23: 0.0,
            e24: 0.0,
            e34: 0.0,
            e1234: 0.0,
        };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "e0", r.e0, 0.0, 1.0);
        check("hodge_rotor", "e1", r.e1, 0.0, 1.0);
        check("hodge_rotor", "e2", r.e2, 0.0, 1.0);
        check("hodge_rotor", "e3", r.e3, 0.0, 1.0);
        check("hodge_rotor", "e4", r.e4, 0.0, 1.0);
        check("hodge_rotor", "e012", r.e012, 0.0, 1.0);
        check("hodge_rotor", "e013", r.e013, 0.0, 1.0);
        check("hodge_rotor", "e014", r.e014, 0.0, 1.0);
        check("hodge_rotor", "e023", r.e023, 0.0, 1.0);
        check("hodge_rotor", "e024", r.e024, 0.0, 1.0);
        check("hodge_rotor", "e034", r.e034, 0.0, 1.0);
        check("hodge_rotor", "e123", r.e123, 0.0, 1.0);
        check("hodge_rotor", "e124", r.e124, 0.0, 1.0);
        check("hodge_rotor", "e134", r.e134, 0.0, 1.0);
        check("hodge_rotor", "e234", r.e234, 0.0, 1.0);
        check("hodge_rotor", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -1264.3368156521244,
            e12: -287.3252839587219,
            e13: 2376.876311146431,
            e14: 112.04392329701801,
            e23: 1273.5563603665785,
            e24: 249.045560951666,
            e34: 346.73705117158244,
            e1234: 107.35736305443703,
        };
        let r = lib::hodge_rotor(a0);
        check("hodge_rotor", "e0", r.e0, 107.3573630544, 2376.876311146);
        check("hodge_rotor", "e1", r.e1, 0.0, 2376.876311146);
        check("hodge_rotor", "e2", r.e2, 0.0, 2376.876311146);
        check("hodge_rotor", "e3", r.e3, 0.0, 2376.876311146);
        check("hodge_rotor", "e4", r.e4, 0.0, 2376.876311146);
        check(
            "hodge_rotor",
            "e012",
            r.e012,
            346.7370511716,
            2376.876311146,
        );
        check(
            "hodge_rotor",
            "e013",
            r.e013,
            -249.0455609517,
            2376.876311146,
        );
        check(
            "hodge_rotor",
            "e014",
            r.e014,
            1273.556360367,
            2376.876311146,
        );
        check("hodge_rotor", "e023", r.e023, 112.043923297, 2376.876311146);
        check(
            "hodge_rotor",
            "e024",
            r.e024,
            -2376.876311146,
            2376.876311146,
        );
        check(
            "hodge_rotor",
            "e034",
            r.e034,
            -287.3252839587,
            2376.876311146,
        );
        check("hodge_rotor", "e123", r.e123, 0.0, 2376.876311146);
        check("hodge_rotor", "e124", r.e124, 0.0, 2376.876311146);
        check("hodge_rotor", "e134", r.e134, 0.0, 2376.876311146);
        check("hodge_rotor", "e234", r.e234, 0.0, 2376.876311146);
        check(
            "hodge_rotor",
            "e01234",
            r.e01234,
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
            e04: 0.0,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "e0", r.e0, 0.0, 1.0);
        check("hodge_translator", "e1", r.e1, 0.0, 1.0);
        check("hodge_translator", "e2", r.e2, 0.0, 1.0);
        check("hodge_translator", "e3", r.e3, 0.0, 1.0);
        check("hodge_translator", "e4", r.e4, 0.0, 1.0);
        check("hodge_translator", "e012", r.e012, 0.0, 1.0);
        check("hodge_translator", "e013", r.e013, 0.0, 1.0);
        check("hodge_translator", "e014", r.e014, 0.0, 1.0);
        check("hodge_translator", "e023", r.e023, 0.0, 1.0);
        check("hodge_translator", "e024", r.e024, 0.0, 1.0);
        check("hodge_translator", "e034", r.e034, 0.0, 1.0);
        check("hodge_translator", "e123", r.e123, 0.0, 1.0);
        check("hodge_translator", "e124", r.e124, 0.0, 1.0);
        check("hodge_translator", "e134", r.e134, 0.0, 1.0);
        check("hodge_translator", "e234", r.e234, 0.0, 1.0);
        check("hodge_translator", "e01234", r.e01234, 0.0, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -413.97734591801765,
            e01: -87.28379956881253,
            e02: -1133.1964175685691,
            e03: 1278.6099763963873,
            e04: -501.17133211705067,
        };
        let r = lib::hodge_translator(a0);
        check("hodge_translator", "e0", r.e0, 0.0, 1278.609976396);
        check("hodge_translator", "e1", r.e1, 0.0, 1278.609976396);
        check("hodge_translator", "e2", r.e2, 0.0, 1278.609976396);
        check("hodge_translator", "e3", r.e3, 0.0, 1278.609976396);
        check("hodge_translator", "e4", r.e4, 0.0, 1278.609976396);
        check("hodge_translator", "e012", r.e012, 0.0, 1278.609976396);
        check("hodge_translator", "e013", r.e013, 0.0, 1278.609976396);
        check("hodge_translator", "e014", r.e014, 0.0, 1278.609976396);
        check("hodge_translator", "e023", r.e023, 0.0, 1278.609976396);
        check("hodge_translator", "e024", r.e024, 0.0, 1278.609976396);
        check("hodge_translator", "e034", r.e034, 0.0, 1278.609976396);
        check(
            "hodge_translator",
            "e123",
            r.e123,
            501.1713321171,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e124",
            r.e124,
            1278.609976396,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e134",
            r.e134,
            1133.196417569,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e234",
            r.e234,
            -87.28379956881,
            1278.609976396,
        );
        check(
            "hodge_translator",
            "e01234",
            r.e01234,
            -413.977345918,
            1278.609976396,
        );
    }
}

#[test]
fn normalize_hyperplane_matches_reference() {
    {
        let a0 = lib::Hyperplane {
            e0: -846.6989698475629,
            e1: -1712.8412441453747,
            e2: 1336.689832143487,
            e3: -130.46550429913725,
            e4: 551.5426151218036,
        };
        let r = lib::normalize_hyperplane(a0);
        check("normalize_hyperplane", "e0", r.e0, -0.3770829151407, 1.0);
        check("normalize_hyperplane", "e1", r.e1, -0.7628250328825, 1.0);
        check("normalize_hyperplane", "e2", r.e2, 0.5953035452899, 1.0);
        check("normalize_hyperplane", "e3", r.e3, -0.05810366427548, 1.0);
        check("normalize_hyperplane", "e4", r.e4, 0.2456331052014, 1.0);
    }
    {
        let a0 = lib::Hyperplane {
            e0: -0.0011360193453147254,
            e1: -0.00037354007090201153,
            e2: -0.0014582817116178981,
            e3: -0.0009011724646632513,
            e4: 0.000590526512101509,
        };
        let r = lib::normalize_hyperplane(a0);
        check("normalize_hyperplane", "e0", r.e0, -0.613665591473, 1.0);
        check("normalize_hyperplane", "e1", r.e1, -0.2017823811666, 1.0);
        check("normalize_hyperplane", "e2", r.e2, -0.7877483009291, 1.0);
        check("normalize_hyperplane", "e3", r.e3, -0.486803799449, 1.0);
        check("normalize_hyperplane", "e4", r.e4, 0.3189961533876, 1.0);
    }
}

#[test]
fn normalize_plane_matches_reference() {
    {
        let a0 = lib::Plane {
            e01: -911.6207976846896,
            e02: -983.7777555368267,
            e03: 1779.5789899151946,
            e04: -105.93155709792244,
            e12: 931.9811265809292,
            e13: 153.13401364538421,
            e14: -1931.0245448542503,
            e23: 1184.9629531688436,
            e24: 480.2604473706552,
            e34: 606.9267692038921,
        };
        let r = lib::normalize_plane(a0);
        check("normalize_plane", "e01", r.e01, -0.5087329047422, 1.0);
        check("normalize_plane", "e02", r.e02, -0.01619530170292, 1.0);
        check("normalize_plane", "e03", r.e03, 0.2818949608245, 1.0);
        check("normalize_plane", "e04", r.e04, 0.2223402101954, 1.0);
        check("normalize_plane", "e12", r.e12, 0.4927531430184, 1.0);
        check("normalize_plane", "e13", r.e13, 0.005147135846689, 1.0);
        check("normalize_plane", "e14", r.e14, -0.7016741408627, 1.0);
        check("normalize_plane", "e23", r.e23, 0.2732042414981, 1.0);
        check("normalize_plane", "e24", r.e24, 0.1930187964439, 1.0);
        check("normalize_plane", "e34", r.e34, 0.3910555379092, 1.0);
    }
    {
        let a0 = lib::Plane {
            e01: -0.001408464205841986,
            e02: -8.86401263184634e-05,
            e03: -0.0015091785118281943,
            e04: 0.0003474807889392604,
            e12: -0.0011662674086782663,
            e13: -0.0005408953464942206,
            e14: 0.001068377872161554,
            e23: -0.0005493821625193278,
            e24: 0.0006564937493938811,
            e34: -0.0016536576610031634,
        };
        let r = lib::normalize_plane(a0);
        check("normalize_plane", "e01", r.e01, 0.02123744683164, 1.0);
        check("normalize_plane", "e02", r.e02, -0.1274540346393, 1.0);
        check("normalize_plane", "e03", r.e03, -0.09222491336313, 1.0);
        check("normalize_plane", "e04", r.e04, 0.2463530532972, 1.0);
        check("normalize_plane", "e12", r.e12, -0.3098663732627, 1.0);
        check("normalize_plane", "e13", r.e13, -0.1585466119268, 1.0);
        check("normalize_plane", "e14", r.e14, 0.561141611137, 1.0);
        check("normalize_plane", "e23", r.e23, -0.3941148917844, 1.0);
        check("normalize_plane", "e24", r.e24, 0.2268052681737, 1.0);
        check("normalize_plane", "e34", r.e34, -0.597661038734, 1.0);
    }
}

#[test]
fn normalize_line_matches_reference() {
    {
        let a0 = lib::Line {
            e012: 1770.3547102831792,
            e013: -886.9597278328436,
            e014: -914.0088990983428,
            e023: -1561.91695802795,
            e024: 269.49628352969535,
            e034: -206.72459282154438,
            e123: 316.1589245982913,
            e124: -579.7916963939404,
            e134: -2306.432083501504,
            e234: -395.1377047053497,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e012", r.e012, -0.09772044357866, 1.0);
        check("normalize_line", "e013", r.e013, -0.2588844069393, 1.0);
        check("normalize_line", "e014", r.e014, -0.2381287730852, 1.0);
        check("normalize_line", "e023", r.e023, -0.04879545643547, 1.0);
        check("normalize_line", "e024", r.e024, -0.03264760382311, 1.0);
        check("normalize_line", "e034", r.e034, 0.03241539337495, 1.0);
        check("normalize_line", "e123", r.e123, 0.1300297499415, 1.0);
        check("normalize_line", "e124", r.e124, -0.2384565591373, 1.0);
        check("normalize_line", "e134", r.e134, -0.9485887120086, 1.0);
        check("normalize_line", "e234", r.e234, -0.1625121194999, 1.0);
    }
    {
        let a0 = lib::Line {
            e012: -0.0010372556192517956,
            e013: 0.0003532812374449031,
            e014: -0.0012223656691424415,
            e023: 0.0007411593664465434,
            e024: 6.287436351310046e-05,
            e034: 0.0007344249023220041,
            e123: 0.0009037624574109527,
            e124: -0.0017496303250594887,
            e134: -0.0007151707724228673,
            e234: -0.0014178906068571043,
        };
        let r = lib::normalize_line(a0);
        check("normalize_line", "e012", r.e012, -0.1514020170259, 1.0);
        check("normalize_line", "e013", r.e013, 0.1727500907929, 1.0);
        check("normalize_line", "e014", r.e014, -0.4542422531545, 1.0);
        check("normalize_line", "e023", r.e023, -0.0428447956663, 1.0);
        check("normalize_line", "e024", r.e024, -0.1545859123555, 1.0);
        check("normalize_line", "e034", r.e034, 0.3049275552664, 1.0);
        check("normalize_line", "e123", r.e123, 0.3572469433852, 1.0);
        check("normalize_line", "e124", r.e124, -0.6916088188396, 1.0);
        check("normalize_line", "e134", r.e134, -0.282698811343, 1.0);
        check("normalize_line", "e234", r.e234, -0.5604759095719, 1.0);
    }
}

#[test]
fn normalize_point_matches_reference() {
    {
        let a0 = lib::Point {
            e0123: 2457.5546251435303,
            e0124: 2276.3486401381665,
            e0134: -418.5256262682632,
            e0234: -583.6966026257817,
            e1234: 496.6075268938962,
        };
        let r = lib::normalize_point(a0);
        check(
            "normalize_point",
            "e0123",
            r.e0123,
            4.948685817379,
            4.948685817379,
        );
        check(
            "normalize_point",
            "e0124",
            r.e0124,
            4.583798103859,
            4.948685817379,
        );
        check(
            "normalize_point",
            "e0134",
            r.e0134,
            -0.8427693975683,
            4.948685817379,
        );
        check(
            "normalize_point",
            "e0234",
            r.e0234,
            -1.175368014006,
            4.948685817379,
        );
        check("normalize_point", "e1234", r.e1234, 1.0, 4.948685817379);
    }
    {
        let a0 = lib::Point {
            e0123: 0.0010723792735561931,
            e0124: -0.0011568236154102715,
            e0134: 0.0008333349975536866,
            e0234: -0.0004152654945160589,
            e1234: 0.0004843184483026265,
        };
        let r = lib::normalize_point(a0);
        check(
            "normalize_point",
            "e0123",
            r.e0123,
            2.214202819064,
            2.388559881344,
        );
        check(
            "normalize_point",
            "e0124",
            r.e0124,
            -2.388559881344,
            2.388559881344,
        );
        check(
            "normalize_point",
            "e0134",
            r.e0134,
            1.720634430661,
            2.388559881344,
        );
        check(
            "normalize_point",
            "e0234",
            r.e0234,
            -0.8574224169478,
            2.388559881344,
        );
        check("normalize_point", "e1234", r.e1234, 1.0, 2.388559881344);
    }
}

#[test]
fn normalize_motor_matches_reference() {
    {
        let a0 = lib::Motor {
            s: 1424.5296331691188,
            e01: -844.8922113221552,
            e02: 243.10884669032677,
            e03: -54.70955133021331,
            e04: 2531.951852638321,
            e12: 1062.4452869622144,
            e13: -770.8311312726912,
            e14: -79.43116571778947,
            e23: 1430.5395782277778,
            e24: -643.8298845456142,
            e34: 930.9381187503831,
            e0123: -82.68173181381997,
            e0124: 958.4395154764751,
            e0134: 564.5415901066916,
            e0234: 647.0301961395182,
            e1234: 1251.7475346001495,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.4309992197198, 1.0);
        check("normalize_motor", "e01", r.e01, 0.07527195335612, 1.0);
        check("normalize_motor", "e02", r.e02, -0.0515329142578, 1.0);
        check("normalize_motor", "e03", r.e03, -0.1122040186461, 1.0);
        check("normalize_motor", "e04", r.e04, 0.4202522412478, 1.0);
        check("normalize_motor", "e12", r.e12, 0.4316782132394, 1.0);
        check("normalize_motor", "e13", r.e13, -0.2352000678381, 1.0);
        check("normalize_motor", "e14", r.e14, 0.05641422006278, 1.0);
        check("normalize_motor", "e23", r.e23, 0.5024366385158, 1.0);
        check("normalize_motor", "e24", r.e24, -0.182669304861, 1.0);
        check("normalize_motor", "e34", r.e34, 0.392832993592, 1.0);
        check("normalize_motor", "e0123", r.e0123, -0.05275459202172, 1.0);
        check("normalize_motor", "e0124", r.e0124, 0.3957572138829, 1.0);
        check("normalize_motor", "e0134", r.e0134, -0.1460423680611, 1.0);
        check("normalize_motor", "e0234", r.e0234, 0.3953836957453, 1.0);
        check("normalize_motor", "e1234", r.e1234, 0.3595323979325, 1.0);
    }
    {
        let a0 = lib::Motor {
            s: 0.0008584399843305738,
            e01: -0.0014232154409077337,
            e02: -0.00026957514500855966,
            e03: 0.0012153069954193324,
            e04: -0.0011318002150717784,
            e12: -0.000786854443443279,
            e13: -0.0006616403393657533,
            e14: -0.0006172349721319872,
            e23: 0.0030594208142628895,
            e24: 0.0008504334049193558,
            e34: 0.001297069348200615,
            e0123: -0.0017055926485497366,
            e0124: 0.0007876346383483246,
            e0134: 0.0004553747200317537,
            e0234: 0.00019642429728175632,
            e1234: 0.002354639024611463,
        };
        let r = lib::normalize_motor(a0);
        check("normalize_motor", "s", r.s, 0.0742485864805, 1.0);
        check("normalize_motor", "e01", r.e01, -0.01667825396408, 1.0);
        check("normalize_motor", "e02", r.e02, -0.04074317914172, 1.0);
        check("normalize_motor", "e03", r.e03, -0.001148285949217, 1.0);
        check("normalize_motor", "e04", r.e04, 0.007204921263039, 1.0);
        check("normalize_motor", "e12", r.e12, -0.1183344394151, 1.0);
        check("normalize_motor", "e13", r.e13, -0.2128241235697, 1.0);
        check("normalize_motor", "e14", r.e14, 0.02638317110689, 1.0);
        check("normalize_motor", "e23", r.e23, 0.7184914422357, 1.0);
        check("normalize_motor", "e24", r.e24, 0.2483632792027, 1.0);
        check("normalize_motor", "e34", r.e34, 0.2739516423922, 1.0);
        check("normalize_motor", "e0123", r.e0123, -0.2763477843205, 1.0);
        check("normalize_motor", "e0124", r.e0124, -0.05279456597977, 1.0);
        check("normalize_motor", "e0134", r.e0134, -0.08178096017766, 1.0);
        check("normalize_motor", "e0234", r.e0234, -0.07676637063473, 1.0);
        check("normalize_motor", "e1234", r.e1234, 0.5305941529753, 1.0);
    }
}

#[test]
fn normalize_rotor_matches_reference() {
    {
        let a0 = lib::Rotor {
            s: 549.2720476169679,
            e12: -345.409064616935,
            e13: -717.7607559610884,
            e14: 184.20450474498276,
            e23: -421.20391076045075,
            e24: 115.94514475845925,
            e34: 1448.258790232714,
            e1234: 1588.730495421317,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, 0.06860387216543, 1.0);
        check("normalize_rotor", "e12", r.e12, 0.008544939240857, 1.0);
        check("normalize_rotor", "e13", r.e13, -0.3418756312727, 1.0);
        check("normalize_rotor", "e14", r.e14, 0.03584786135688, 1.0);
        check("normalize_rotor", "e23", r.e23, -0.1715981619807, 1.0);
        check("normalize_rotor", "e24", r.e24, 0.1356606991228, 1.0);
        check("normalize_rotor", "e34", r.e34, 0.6231536135626, 1.0);
        check("normalize_rotor", "e1234", r.e1234, 0.6639926925332, 1.0);
    }
    {
        let a0 = lib::Rotor {
            s: -0.0007912368044095975,
            e12: -0.0009863607112336119,
            e13: -0.0018398910256757406,
            e14: -0.00054022075572395,
            e23: 0.0007757057027043734,
            e24: 0.0010108730344248042,
            e34: -0.0008745098258332565,
            e1234: 0.001216955932208774,
        };
        let r = lib::normalize_rotor(a0);
        check("normalize_rotor", "s", r.s, -0.1218997586942, 1.0);
        check("normalize_rotor", "e12", r.e12, -0.2695846959165, 1.0);
        check("normalize_rotor", "e13", r.e13, -0.6164294072311, 1.0);
        check("normalize_rotor", "e14", r.e14, -0.3773236527549, 1.0);
        check("normalize_rotor", "e23", r.e23, 0.4367964017237, 1.0);
        check("normalize_rotor", "e24", r.e24, 0.1035434720953, 1.0);
        check("normalize_rotor", "e34", r.e34, -0.2003862628792, 1.0);
        check("normalize_rotor", "e1234", r.e1234, 0.3852780632314, 1.0);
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
            e04: -752.1189879311779,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, -1.0, 1.0);
        check("normalize_translator", "e01", r.e01, -0.3299614392933, 1.0);
        check("normalize_translator", "e02", r.e02, 0.314485204965, 1.0);
        check("normalize_translator", "e03", r.e03, 0.3685025120255, 1.0);
        check("normalize_translator", "e04", r.e04, -0.2695681553115, 1.0);
    }
    {
        let a0 = lib::Translator {
            s: -0.0005730497706106835,
            e01: 8.774640482863728e-05,
            e02: -1.6778107443316476e-05,
            e03: 0.00026649091935393465,
            e04: 0.0009575869028160447,
        };
        let r = lib::normalize_translator(a0);
        check("normalize_translator", "s", r.s, -1.0, 1.671036185558);
        check(
            "normalize_translator",
            "e01",
            r.e01,
            0.1531217868478,
            1.671036185558,
        );
        check(
            "normalize_translator",
            "e02",
            r.e02,
            -0.02927862169011,
            1.671036185558,
        );
        check(
            "normalize_translator",
            "e03",
            r.e03,
            0.4650397452737,
            1.671036185558,
        );
        check(
            "normalize_translator",
            "e04",
            r.e04,
            1.671036185558,
            1.671036185558,
        );
    }
}
