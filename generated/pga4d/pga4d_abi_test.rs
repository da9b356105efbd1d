//! The crate's ABI as the manifest describes it (written by pgagen): every type is a
//! `#[repr(C)]` array of its fields in blade order, Copy and Default (zero).

#[test]
fn direction_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Direction>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Direction, e0123), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Direction, e0124), size);
    assert_eq!(core::mem::offset_of!(pga4d::Direction, e0134), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Direction, e0234), 3 * size);
    let zero = pga4d::Direction::default();
    assert!([zero.e0123, zero.e0124, zero.e0134, zero.e0234]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn flector_is_an_array_of_its_16_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Flector>(), 16 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e0), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e1), size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e4), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e012), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e013), 6 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e014), 7 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e023), 8 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e024), 9 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e034), 10 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e123), 11 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e124), 12 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e134), 13 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e234), 14 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Flector, e01234), 15 * size);
    let zero = pga4d::Flector::default();
    assert!([
        zero.e0,
        zero.e1,
        zero.e2,
        zero.e3,
        zero.e4,
        zero.e012,
        zero.e013,
        zero.e014,
        zero.e023,
        zero.e024,
        zero.e034,
        zero.e123,
        zero.e124,
        zero.e134,
        zero.e234,
        zero.e01234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn hyperplane_is_an_array_of_its_5_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Hyperplane>(), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Hyperplane, e0), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Hyperplane, e1), size);
    assert_eq!(core::mem::offset_of!(pga4d::Hyperplane, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Hyperplane, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Hyperplane, e4), 4 * size);
    let zero = pga4d::Hyperplane::default();
    assert!([zero.e0, zero.e1, zero.e2, zero.e3, zero.e4]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn line_is_an_array_of_its_10_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Line>(), 10 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e012), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e013), size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e014), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e023), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e024), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e034), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e123), 6 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e124), 7 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e134), 8 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Line, e234), 9 * size);
    let zero = pga4d::Line::default();
    assert!([
        zero.e012, zero.e013, zero.e014, zero.e023, zero.e024, zero.e034, zero.e123, zero.e124,
        zero.e134, zero.e234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_is_an_array_of_its_16_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Motor>(), 16 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, s), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e01), size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e02), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e03), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e04), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e12), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e13), 6 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e14), 7 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e23), 8 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e24), 9 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e34), 10 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e0123), 11 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e0124), 12 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e0134), 13 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e0234), 14 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Motor, e1234), 15 * size);
    let zero = pga4d::Motor::default();
    assert!([
        zero.s, zero.e01, zero.e02, zero.e03, zero.e04, zero.e12, zero.e13, zero.e14, zero.e23,
        zero.e24, zero.e34, zero.e0123, zero.e0124, zero.e0134, zero.e0234, zero.e1234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_direction_coefs_is_an_array_of_its_16_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga4d::MotorOnDirectionCoefs>(),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0123_e0123),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0123_e0124),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0123_e0134),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0123_e0234),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0124_e0123),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0124_e0124),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0124_e0134),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0124_e0234),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0134_e0123),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0134_e0124),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0134_e0134),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0134_e0234),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0234_e0123),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0234_e0124),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0234_e0134),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnDirectionCoefs, e0234_e0234),
        15 * size
    );
    let zero = pga4d::MotorOnDirectionCoefs::default();
    assert!([
        zero.e0123_e0123,
        zero.e0123_e0124,
        zero.e0123_e0134,
        zero.e0123_e0234,
        zero.e0124_e0123,
        zero.e0124_e0124,
        zero.e0124_e0134,
        zero.e0124_e0234,
        zero.e0134_e0123,
        zero.e0134_e0124,
        zero.e0134_e0134,
        zero.e0134_e0234,
        zero.e0234_e0123,
        zero.e0234_e0124,
        zero.e0234_e0134,
        zero.e0234_e0234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_hyperplane_coefs_is_an_array_of_its_20_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga4d::MotorOnHyperplaneCoefs>(),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e0_e1),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e0_e2),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e0_e3),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e0_e4),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e1_e1),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e1_e2),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e1_e3),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e1_e4),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e2_e1),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e2_e2),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e2_e3),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e2_e4),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e3_e1),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e3_e2),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e3_e3),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e3_e4),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e4_e1),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e4_e2),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e4_e3),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnHyperplaneCoefs, e4_e4),
        19 * size
    );
    let zero = pga4d::MotorOnHyperplaneCoefs::default();
    assert!([
        zero.e0_e1, zero.e0_e2, zero.e0_e3, zero.e0_e4, zero.e1_e1, zero.e1_e2, zero.e1_e3,
        zero.e1_e4, zero.e2_e1, zero.e2_e2, zero.e2_e3, zero.e2_e4, zero.e3_e1, zero.e3_e2,
        zero.e3_e3, zero.e3_e4, zero.e4_e1, zero.e4_e2, zero.e4_e3, zero.e4_e4
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_line_coefs_is_an_array_of_its_58_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::MotorOnLineCoefs>(), 58 * size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c1), size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c4), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnLineCoefs, c5), 5 * size);
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e012_e123),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e012_e124),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e012_e134),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e012_e234),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c10),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c11),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c12),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c13),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c14),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c15),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e013_e123),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e013_e124),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e013_e134),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e013_e234),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c20),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c21),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c22),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c23),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c24),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, c25),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e014_e123),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e014_e124),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e014_e134),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e014_e234),
        29 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e023_e123),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e023_e124),
        31 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e023_e134),
        32 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e023_e234),
        33 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e024_e123),
        34 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e024_e124),
        35 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e024_e134),
        36 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e024_e234),
        37 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e034_e123),
        38 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e034_e124),
        39 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e034_e134),
        40 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e034_e234),
        41 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e123_e123),
        42 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e123_e124),
        43 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e123_e134),
        44 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e123_e234),
        45 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e124_e123),
        46 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e124_e124),
        47 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e124_e134),
        48 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e124_e234),
        49 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e134_e123),
        50 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e134_e124),
        51 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e134_e134),
        52 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e134_e234),
        53 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e234_e123),
        54 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e234_e124),
        55 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e234_e134),
        56 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnLineCoefs, e234_e234),
        57 * size
    );
    let zero = pga4d::MotorOnLineCoefs::default();
    assert!([
        zero.c0,
        zero.c1,
        zero.c2,
        zero.c3,
        zero.c4,
        zero.c5,
        zero.e012_e123,
        zero.e012_e124,
        zero.e012_e134,
        zero.e012_e234,
        zero.c10,
        zero.c11,
        zero.c12,
        zero.c13,
        zero.c14,
        zero.c15,
        zero.e013_e123,
        zero.e013_e124,
        zero.e013_e134,
        zero.e013_e234,
        zero.c20,
        zero.c21,
        zero.c22,
        zero.c23,
        zero.c24,
        zero.c25,
        zero.e014_e123,
        zero.e014_e124,
        zero.e014_e134,
        zero.e014_e234,
        zero.e023_e123,
        zero.e023_e124,
        zero.e023_e134,
        zero.e023_e234,
        zero.e024_e123,
        zero.e024_e124,
        zero.e024_e134,
        zero.e024_e234,
        zero.e034_e123,
        zero.e034_e124,
        zero.e034_e134,
        zero.e034_e234,
        zero.e123_e123,
        zero.e123_e124,
        zero.e123_e134,
        zero.e123_e234,
        zero.e124_e123,
        zero.e124_e124,
        zero.e124_e134,
        zero.e124_e234,
        zero.e134_e123,
        zero.e134_e124,
        zero.e134_e134,
        zero.e134_e234,
        zero.e234_e123,
        zero.e234_e124,
        zero.e234_e134,
        zero.e234_e234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_plane_coefs_is_an_array_of_its_58_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::MotorOnPlaneCoefs>(), 58 * size);
    assert_eq!(core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e01), 0);
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e02),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e03),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e04),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e12),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e13),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e14),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e23),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e24),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e01_e34),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e01),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e02),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e03),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e04),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e12),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e13),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e14),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e23),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e24),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e02_e34),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e01),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e02),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e03),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e04),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e12),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e13),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e14),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e23),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e24),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e03_e34),
        29 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e01),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e02),
        31 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e03),
        32 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e04),
        33 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e12),
        34 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e13),
        35 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e14),
        36 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e23),
        37 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e24),
        38 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, e04_e34),
        39 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c40),
        40 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c41),
        41 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c42),
        42 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c43),
        43 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c44),
        44 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c45),
        45 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c46),
        46 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c47),
        47 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c48),
        48 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c49),
        49 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c50),
        50 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c51),
        51 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c52),
        52 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c53),
        53 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c54),
        54 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c55),
        55 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c56),
        56 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPlaneCoefs, c57),
        57 * size
    );
    let zero = pga4d::MotorOnPlaneCoefs::default();
    assert!([
        zero.e01_e01,
        zero.e01_e02,
        zero.e01_e03,
        zero.e01_e04,
        zero.e01_e12,
        zero.e01_e13,
        zero.e01_e14,
        zero.e01_e23,
        zero.e01_e24,
        zero.e01_e34,
        zero.e02_e01,
        zero.e02_e02,
        zero.e02_e03,
        zero.e02_e04,
        zero.e02_e12,
        zero.e02_e13,
        zero.e02_e14,
        zero.e02_e23,
        zero.e02_e24,
        zero.e02_e34,
        zero.e03_e01,
        zero.e03_e02,
        zero.e03_e03,
        zero.e03_e04,
        zero.e03_e12,
        zero.e03_e13,
        zero.e03_e14,
        zero.e03_e23,
        zero.e03_e24,
        zero.e03_e34,
        zero.e04_e01,
        zero.e04_e02,
        zero.e04_e03,
        zero.e04_e04,
        zero.e04_e12,
        zero.e04_e13,
        zero.e04_e14,
        zero.e04_e23,
        zero.e04_e24,
        zero.e04_e34,
        zero.c40,
        zero.c41,
        zero.c42,
        zero.c43,
        zero.c44,
        zero.c45,
        zero.c46,
        zero.c47,
        zero.c48,
        zero.c49,
        zero.c50,
        zero.c51,
        zero.c52,
        zero.c53,
        zero.c54,
        zero.c55,
        zero.c56,
        zero.c57
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_point_coefs_is_an_array_of_its_20_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::MotorOnPointCoefs>(), 20 * size);
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0123_e0123),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0123_e0124),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0123_e0134),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0123_e0234),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0123_e1234),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0124_e0123),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0124_e0124),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0124_e0134),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0124_e0234),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0124_e1234),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0134_e0123),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0134_e0124),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0134_e0134),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0134_e0234),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0134_e1234),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0234_e0123),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0234_e0124),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0234_e0134),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0234_e0234),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnPointCoefs, e0234_e1234),
        19 * size
    );
    let zero = pga4d::MotorOnPointCoefs::default();
    assert!([
        zero.e0123_e0123,
        zero.e0123_e0124,
        zero.e0123_e0134,
        zero.e0123_e0234,
        zero.e0123_e1234,
        zero.e0124_e0123,
        zero.e0124_e0124,
        zero.e0124_e0134,
        zero.e0124_e0234,
        zero.e0124_e1234,
        zero.e0134_e0123,
        zero.e0134_e0124,
        zero.e0134_e0134,
        zero.e0134_e0234,
        zero.e0134_e1234,
        zero.e0234_e0123,
        zero.e0234_e0124,
        zero.e0234_e0134,
        zero.e0234_e0234,
        zero.e0234_e1234
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_unit_point_coefs_is_an_array_of_its_20_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga4d::MotorOnUnitPointCoefs>(),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0123_e0123),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0123_e0124),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0123_e0134),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0123_e0234),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0123_1),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0124_e0123),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0124_e0124),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0124_e0134),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0124_e0234),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0124_1),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0134_e0123),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0134_e0124),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0134_e0134),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0134_e0234),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0134_1),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0234_e0123),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0234_e0124),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0234_e0134),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0234_e0234),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga4d::MotorOnUnitPointCoefs, e0234_1),
        19 * size
    );
    let zero = pga4d::MotorOnUnitPointCoefs::default();
    assert!([
        zero.e0123_e0123,
        zero.e0123_e0124,
        zero.e0123_e0134,
        zero.e0123_e0234,
        zero.e0123_1,
        zero.e0124_e0123,
        zero.e0124_e0124,
        zero.e0124_e0134,
        zero.e0124_e0234,
        zero.e0124_1,
        zero.e0134_e0123,
        zero.e0134_e0124,
        zero.e0134_e0134,
        zero.e0134_e0234,
        zero.e0134_1,
        zero.e0234_e0123,
        zero.e0234_e0124,
        zero.e0234_e0134,
        zero.e0234_e0234,
        zero.e0234_1
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn plane_is_an_array_of_its_10_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Plane>(), 10 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e01), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e02), size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e03), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e04), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e12), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e13), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e14), 6 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e23), 7 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e24), 8 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Plane, e34), 9 * size);
    let zero = pga4d::Plane::default();
    assert!([
        zero.e01, zero.e02, zero.e03, zero.e04, zero.e12, zero.e13, zero.e14, zero.e23, zero.e24,
        zero.e34
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn point_is_an_array_of_its_5_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Point>(), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Point, e0123), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Point, e0124), size);
    assert_eq!(core::mem::offset_of!(pga4d::Point, e0134), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Point, e0234), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Point, e1234), 4 * size);
    let zero = pga4d::Point::default();
    assert!([zero.e0123, zero.e0124, zero.e0134, zero.e0234, zero.e1234]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn pseudoscalar_is_an_array_of_its_1_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Pseudoscalar>(), size);
    assert_eq!(core::mem::offset_of!(pga4d::Pseudoscalar, e01234), 0);
    let zero = pga4d::Pseudoscalar::default();
    assert!([zero.e01234].iter().all(|v| *v == 0.0));
}

#[test]
fn rotor_is_an_array_of_its_8_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Rotor>(), 8 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, s), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e12), size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e13), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e14), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e23), 4 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e24), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e34), 6 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Rotor, e1234), 7 * size);
    let zero = pga4d::Rotor::default();
    assert!(
        [zero.s, zero.e12, zero.e13, zero.e14, zero.e23, zero.e24, zero.e34, zero.e1234]
            .iter()
            .all(|v| *v == 0.0)
    );
}

#[test]
fn translator_is_an_array_of_its_5_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga4d::Translator>(), 5 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Translator, s), 0);
    assert_eq!(core::mem::offset_of!(pga4d::Translator, e01), size);
    assert_eq!(core::mem::offset_of!(pga4d::Translator, e02), 2 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Translator, e03), 3 * size);
    assert_eq!(core::mem::offset_of!(pga4d::Translator, e04), 4 * size);
    let zero = pga4d::Translator::default();
    assert!([zero.s, zero.e01, zero.e02, zero.e03, zero.e04]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
#[should_panic]
fn motor_on_unit_point_batch_checks_lengths() {
    let short = [pga4d::Point::default(); 2];
    let mut out = [pga4d::Point::default(); 3];
    pga4d::motor_on_unit_point_batch(pga4d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_hyperplane_batch_checks_lengths() {
    let short = [pga4d::Hyperplane::default(); 2];
    let mut out = [pga4d::Hyperplane::default(); 3];
    pga4d::motor_on_hyperplane_batch(pga4d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_plane_batch_checks_lengths() {
    let short = [pga4d::Plane::default(); 2];
    let mut out = [pga4d::Plane::default(); 3];
    pga4d::motor_on_plane_batch(pga4d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_line_batch_checks_lengths() {
    let short = [pga4d::Line::default(); 2];
    let mut out = [pga4d::Line::default(); 3];
    pga4d::motor_on_line_batch(pga4d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_point_batch_checks_lengths() {
    let short = [pga4d::Point::default(); 2];
    let mut out = [pga4d::Point::default(); 3];
    pga4d::motor_on_point_batch(pga4d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_direction_batch_checks_lengths() {
    let short = [pga4d::Direction::default(); 2];
    let mut out = [pga4d::Direction::default(); 3];
    pga4d::motor_on_direction_batch(pga4d::Motor::default(), &short, &mut out);
}
