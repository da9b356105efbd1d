//! The crate's ABI as the manifest describes it (written by pgagen): every type is a
//! `#[repr(C)]` array of its fields in blade order, Copy and Default (zero).

#[test]
fn direction_is_an_array_of_its_5_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Direction>(), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Direction, e01234), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Direction, e01235), size);
    assert_eq!(core::mem::offset_of!(pga5d::Direction, e01245), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Direction, e01345), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Direction, e02345), 4 * size);
    let zero = pga5d::Direction::default();
    assert!([
        zero.e01234,
        zero.e01235,
        zero.e01245,
        zero.e01345,
        zero.e02345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn flector_is_an_array_of_its_32_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Flector>(), 32 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e0), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e1), size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e4), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e5), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e012), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e013), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e014), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e015), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e023), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e024), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e025), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e034), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e035), 14 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e045), 15 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e123), 16 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e124), 17 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e125), 18 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e134), 19 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e135), 20 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e145), 21 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e234), 22 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e235), 23 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e245), 24 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e345), 25 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e01234), 26 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e01235), 27 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e01245), 28 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e01345), 29 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e02345), 30 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Flector, e12345), 31 * size);
    let zero = pga5d::Flector::default();
    assert!([
        zero.e0,
        zero.e1,
        zero.e2,
        zero.e3,
        zero.e4,
        zero.e5,
        zero.e012,
        zero.e013,
        zero.e014,
        zero.e015,
        zero.e023,
        zero.e024,
        zero.e025,
        zero.e034,
        zero.e035,
        zero.e045,
        zero.e123,
        zero.e124,
        zero.e125,
        zero.e134,
        zero.e135,
        zero.e145,
        zero.e234,
        zero.e235,
        zero.e245,
        zero.e345,
        zero.e01234,
        zero.e01235,
        zero.e01245,
        zero.e01345,
        zero.e02345,
        zero.e12345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn hyperplane_is_an_array_of_its_6_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Hyperplane>(), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e0), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e1), size);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e4), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Hyperplane, e5), 5 * size);
    let zero = pga5d::Hyperplane::default();
    assert!([zero.e0, zero.e1, zero.e2, zero.e3, zero.e4, zero.e5]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn line_is_an_array_of_its_15_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Line>(), 15 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0123), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0124), size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0125), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0134), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0135), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0145), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0234), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0235), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0245), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e0345), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e1234), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e1235), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e1245), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e1345), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Line, e2345), 14 * size);
    let zero = pga5d::Line::default();
    assert!([
        zero.e0123, zero.e0124, zero.e0125, zero.e0134, zero.e0135, zero.e0145, zero.e0234,
        zero.e0235, zero.e0245, zero.e0345, zero.e1234, zero.e1235, zero.e1245, zero.e1345,
        zero.e2345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_is_an_array_of_its_32_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Motor>(), 32 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, s), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e01), size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e02), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e03), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e04), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e05), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e12), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e13), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e14), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e15), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e23), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e24), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e25), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e34), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e35), 14 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e45), 15 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0123), 16 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0124), 17 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0125), 18 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0134), 19 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0135), 20 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0145), 21 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0234), 22 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0235), 23 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0245), 24 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e0345), 25 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e1234), 26 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e1235), 27 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e1245), 28 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e1345), 29 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e2345), 30 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Motor, e012345), 31 * size);
    let zero = pga5d::Motor::default();
    assert!([
        zero.s,
        zero.e01,
        zero.e02,
        zero.e03,
        zero.e04,
        zero.e05,
        zero.e12,
        zero.e13,
        zero.e14,
        zero.e15,
        zero.e23,
        zero.e24,
        zero.e25,
        zero.e34,
        zero.e35,
        zero.e45,
        zero.e0123,
        zero.e0124,
        zero.e0125,
        zero.e0134,
        zero.e0135,
        zero.e0145,
        zero.e0234,
        zero.e0235,
        zero.e0245,
        zero.e0345,
        zero.e1234,
        zero.e1235,
        zero.e1245,
        zero.e1345,
        zero.e2345,
        zero.e012345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_direction_coefs_is_an_array_of_its_25_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga5d::MotorOnDirectionCoefs>(),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01234_e01234),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01234_e01235),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01234_e01245),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01234_e01345),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01234_e02345),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01235_e01234),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01235_e01235),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01235_e01245),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01235_e01345),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01235_e02345),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01245_e01234),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01245_e01235),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01245_e01245),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01245_e01345),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01245_e02345),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01345_e01234),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01345_e01235),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01345_e01245),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01345_e01345),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e01345_e02345),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e02345_e01234),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e02345_e01235),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e02345_e01245),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e02345_e01345),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnDirectionCoefs, e02345_e02345),
        24 * size
    );
    let zero = pga5d::MotorOnDirectionCoefs::default();
    assert!([
        zero.e01234_e01234,
        zero.e01234_e01235,
        zero.e01234_e01245,
        zero.e01234_e01345,
        zero.e01234_e02345,
        zero.e01235_e01234,
        zero.e01235_e01235,
        zero.e01235_e01245,
        zero.e01235_e01345,
        zero.e01235_e02345,
        zero.e01245_e01234,
        zero.e01245_e01235,
        zero.e01245_e01245,
        zero.e01245_e01345,
        zero.e01245_e02345,
        zero.e01345_e01234,
        zero.e01345_e01235,
        zero.e01345_e01245,
        zero.e01345_e01345,
        zero.e01345_e02345,
        zero.e02345_e01234,
        zero.e02345_e01235,
        zero.e02345_e01245,
        zero.e02345_e01345,
        zero.e02345_e02345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_hyperplane_coefs_is_an_array_of_its_30_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga5d::MotorOnHyperplaneCoefs>(),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e0_e1),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e0_e2),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e0_e3),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e0_e4),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e0_e5),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e1_e1),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e1_e2),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e1_e3),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e1_e4),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e1_e5),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e2_e1),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e2_e2),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e2_e3),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e2_e4),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e2_e5),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e3_e1),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e3_e2),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e3_e3),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e3_e4),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e3_e5),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e4_e1),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e4_e2),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e4_e3),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e4_e4),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e4_e5),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e5_e1),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e5_e2),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e5_e3),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e5_e4),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnHyperplaneCoefs, e5_e5),
        29 * size
    );
    let zero = pga5d::MotorOnHyperplaneCoefs::default();
    assert!([
        zero.e0_e1, zero.e0_e2, zero.e0_e3, zero.e0_e4, zero.e0_e5, zero.e1_e1, zero.e1_e2,
        zero.e1_e3, zero.e1_e4, zero.e1_e5, zero.e2_e1, zero.e2_e2, zero.e2_e3, zero.e2_e4,
        zero.e2_e5, zero.e3_e1, zero.e3_e2, zero.e3_e3, zero.e3_e4, zero.e3_e5, zero.e4_e1,
        zero.e4_e2, zero.e4_e3, zero.e4_e4, zero.e4_e5, zero.e5_e1, zero.e5_e2, zero.e5_e3,
        zero.e5_e4, zero.e5_e5
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_line_coefs_is_an_array_of_its_175_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::MotorOnLineCoefs>(), 175 * size);
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0123),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0124),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0125),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0134),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0135),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0145),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0234),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0235),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0245),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e0345),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e1234),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e1235),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e1245),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e1345),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0123_e2345),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0123),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0124),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0125),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0134),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0135),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0145),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0234),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0235),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0245),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e0345),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e1234),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e1235),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e1245),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e1345),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0124_e2345),
        29 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0123),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0124),
        31 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0125),
        32 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0134),
        33 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0135),
        34 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0145),
        35 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0234),
        36 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0235),
        37 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0245),
        38 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e0345),
        39 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e1234),
        40 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e1235),
        41 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e1245),
        42 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e1345),
        43 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0125_e2345),
        44 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0123),
        45 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0124),
        46 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0125),
        47 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0134),
        48 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0135),
        49 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0145),
        50 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0234),
        51 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0235),
        52 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0245),
        53 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e0345),
        54 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e1234),
        55 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e1235),
        56 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e1245),
        57 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e1345),
        58 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0134_e2345),
        59 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0123),
        60 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0124),
        61 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0125),
        62 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0134),
        63 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0135),
        64 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0145),
        65 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0234),
        66 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0235),
        67 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0245),
        68 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e0345),
        69 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e1234),
        70 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e1235),
        71 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e1245),
        72 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e1345),
        73 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0135_e2345),
        74 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0123),
        75 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0124),
        76 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0125),
        77 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0134),
        78 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0135),
        79 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0145),
        80 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0234),
        81 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0235),
        82 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0245),
        83 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e0345),
        84 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e1234),
        85 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e1235),
        86 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e1245),
        87 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e1345),
        88 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0145_e2345),
        89 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0123),
        90 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0124),
        91 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0125),
        92 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0134),
        93 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0135),
        94 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0145),
        95 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0234),
        96 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0235),
        97 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0245),
        98 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e0345),
        99 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e1234),
        100 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e1235),
        101 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e1245),
        102 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e1345),
        103 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0234_e2345),
        104 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0123),
        105 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0124),
        106 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0125),
        107 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0134),
        108 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0135),
        109 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0145),
        110 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0234),
        111 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0235),
        112 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0245),
        113 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e0345),
        114 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e1234),
        115 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e1235),
        116 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e1245),
        117 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e1345),
        118 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0235_e2345),
        119 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0123),
        120 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0124),
        121 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0125),
        122 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0134),
        123 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0135),
        124 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0145),
        125 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0234),
        126 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0235),
        127 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0245),
        128 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e0345),
        129 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e1234),
        130 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e1235),
        131 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e1245),
        132 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e1345),
        133 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0245_e2345),
        134 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0123),
        135 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0124),
        136 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0125),
        137 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0134),
        138 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0135),
        139 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0145),
        140 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0234),
        141 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0235),
        142 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0245),
        143 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e0345),
        144 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e1234),
        145 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e1235),
        146 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e1245),
        147 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e1345),
        148 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e0345_e2345),
        149 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1234_e1234),
        150 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1234_e1235),
        151 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1234_e1245),
        152 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1234_e1345),
        153 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1234_e2345),
        154 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1235_e1234),
        155 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1235_e1235),
        156 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1235_e1245),
        157 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1235_e1345),
        158 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1235_e2345),
        159 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1245_e1234),
        160 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1245_e1235),
        161 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1245_e1245),
        162 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1245_e1345),
        163 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1245_e2345),
        164 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1345_e1234),
        165 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1345_e1235),
        166 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1345_e1245),
        167 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1345_e1345),
        168 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e1345_e2345),
        169 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e2345_e1234),
        170 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e2345_e1235),
        171 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e2345_e1245),
        172 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e2345_e1345),
        173 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnLineCoefs, e2345_e2345),
        174 * size
    );
    let zero = pga5d::MotorOnLineCoefs::default();
    assert!([
        zero.e0123_e0123,
        zero.e0123_e0124,
        zero.e0123_e0125,
        zero.e0123_e0134,
        zero.e0123_e0135,
        zero.e0123_e0145,
        zero.e0123_e0234,
        zero.e0123_e0235,
        zero.e0123_e0245,
        zero.e0123_e0345,
        zero.e0123_e1234,
        zero.e0123_e1235,
        zero.e0123_e1245,
        zero.e0123_e1345,
        zero.e0123_e2345,
        zero.e0124_e0123,
        zero.e0124_e0124,
        zero.e0124_e0125,
        zero.e0124_e0134,
        zero.e0124_e0135,
        zero.e0124_e0145,
        zero.e0124_e0234,
        zero.e0124_e0235,
        zero.e0124_e0245,
        zero.e0124_e0345,
        zero.e0124_e1234,
        zero.e0124_e1235,
        zero.e0124_e1245,
        zero.e0124_e1345,
        zero.e0124_e2345,
        zero.e0125_e0123,
        zero.e0125_e0124,
        zero.e0125_e0125,
        zero.e0125_e0134,
        zero.e0125_e0135,
        zero.e0125_e0145,
        zero.e0125_e0234,
        zero.e0125_e0235,
        zero.e0125_e0245,
        zero.e0125_e0345,
        zero.e0125_e1234,
        zero.e0125_e1235,
        zero.e0125_e1245,
        zero.e0125_e1345,
        zero.e0125_e2345,
        zero.e0134_e0123,
        zero.e0134_e0124,
        zero.e0134_e0125,
        zero.e0134_e0134,
        zero.e0134_e0135,
        zero.e0134_e0145,
        zero.e0134_e0234,
        zero.e0134_e0235,
        zero.e0134_e0245,
        zero.e0134_e0345,
        zero.e0134_e1234,
        zero.e0134_e1235,
        zero.e0134_e1245,
        zero.e0134_e1345,
        zero.e0134_e2345,
        zero.e0135_e0123,
        zero.e0135_e0124,
        zero.e0135_e0125,
        zero.e0135_e0134,
        zero.e0135_e0135,
        zero.e0135_e0145,
        zero.e0135_e0234,
        zero.e0135_e0235,
        zero.e0135_e0245,
        zero.e0135_e0345,
        zero.e0135_e1234,
        zero.e0135_e1235,
        zero.e0135_e1245,
        zero.e0135_e1345,
        zero.e0135_e2345,
        zero.e0145_e0123,
        zero.e0145_e0124,
        zero.e0145_e0125,
        zero.e0145_e0134,
        zero.e0145_e0135,
        zero.e0145_e0145,
        zero.e0145_e0234,
        zero.e0145_e0235,
        zero.e0145_e0245,
        zero.e0145_e0345,
        zero.e0145_e1234,
        zero.e0145_e1235,
        zero.e0145_e1245,
        zero.e0145_e1345,
        zero.e0145_e2345,
        zero.e0234_e0123,
        zero.e0234_e0124,
        zero.e0234_e0125,
        zero.e0234_e0134,
        zero.e0234_e0135,
        zero.e0234_e0145,
        zero.e0234_e0234,
        zero.e0234_e0235,
        zero.e0234_e0245,
        zero.e0234_e0345,
        zero.e0234_e1234,
        zero.e0234_e1235,
        zero.e0234_e1245,
        zero.e0234_e1345,
        zero.e0234_e2345,
        zero.e0235_e0123,
        zero.e0235_e0124,
        zero.e0235_e0125,
        zero.e0235_e0134,
        zero.e0235_e0135,
        zero.e0235_e0145,
        zero.e0235_e0234,
        zero.e0235_e0235,
        zero.e0235_e0245,
        zero.e0235_e0345,
        zero.e0235_e1234,
        zero.e0235_e1235,
        zero.e0235_e1245,
        zero.e0235_e1345,
        zero.e0235_e2345,
        zero.e0245_e0123,
        zero.e0245_e0124,
        zero.e0245_e0125,
        zero.e0245_e0134,
        zero.e0245_e0135,
        zero.e0245_e0145,
        zero.e0245_e0234,
        zero.e0245_e0235,
        zero.e0245_e0245,
        zero.e0245_e0345,
        zero.e0245_e1234,
        zero.e0245_e1235,
        zero.e0245_e1245,
        zero.e0245_e1345,
        zero.e0245_e2345,
        zero.e0345_e0123,
        zero.e0345_e0124,
        zero.e0345_e0125,
        zero.e0345_e0134,
        zero.e0345_e0135,
        zero.e0345_e0145,
        zero.e0345_e0234,
        zero.e0345_e0235,
        zero.e0345_e0245,
        zero.e0345_e0345,
        zero.e0345_e1234,
        zero.e0345_e1235,
        zero.e0345_e1245,
        zero.e0345_e1345,
        zero.e0345_e2345,
        zero.e1234_e1234,
        zero.e1234_e1235,
        zero.e1234_e1245,
        zero.e1234_e1345,
        zero.e1234_e2345,
        zero.e1235_e1234,
        zero.e1235_e1235,
        zero.e1235_e1245,
        zero.e1235_e1345,
        zero.e1235_e2345,
        zero.e1245_e1234,
        zero.e1245_e1235,
        zero.e1245_e1245,
        zero.e1245_e1345,
        zero.e1245_e2345,
        zero.e1345_e1234,
        zero.e1345_e1235,
        zero.e1345_e1245,
        zero.e1345_e1345,
        zero.e1345_e2345,
        zero.e2345_e1234,
        zero.e2345_e1235,
        zero.e2345_e1245,
        zero.e2345_e1345,
        zero.e2345_e2345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_plane_coefs_is_an_array_of_its_200_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::MotorOnPlaneCoefs>(), 200 * size);
    assert_eq!(core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c1), size);
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c2),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c3),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c4),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c5),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c6),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c7),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c8),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c9),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e123),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e124),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e125),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e134),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e135),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e145),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e234),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e235),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e245),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e012_e345),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c20),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c21),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c22),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c23),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c24),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c25),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c26),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c27),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c28),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c29),
        29 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e123),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e124),
        31 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e125),
        32 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e134),
        33 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e135),
        34 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e145),
        35 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e234),
        36 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e235),
        37 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e245),
        38 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e013_e345),
        39 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c40),
        40 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c41),
        41 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c42),
        42 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c43),
        43 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c44),
        44 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c45),
        45 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c46),
        46 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c47),
        47 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c48),
        48 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c49),
        49 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e123),
        50 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e124),
        51 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e125),
        52 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e134),
        53 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e135),
        54 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e145),
        55 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e234),
        56 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e235),
        57 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e245),
        58 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e014_e345),
        59 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c60),
        60 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c61),
        61 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c62),
        62 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c63),
        63 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c64),
        64 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c65),
        65 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c66),
        66 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c67),
        67 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c68),
        68 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c69),
        69 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e123),
        70 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e124),
        71 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e125),
        72 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e134),
        73 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e135),
        74 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e145),
        75 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e234),
        76 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e235),
        77 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e245),
        78 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e015_e345),
        79 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c80),
        80 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c81),
        81 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c82),
        82 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c83),
        83 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c84),
        84 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c85),
        85 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c86),
        86 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c87),
        87 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c88),
        88 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c89),
        89 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e123),
        90 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e124),
        91 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e125),
        92 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e134),
        93 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e135),
        94 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e145),
        95 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e234),
        96 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e235),
        97 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e245),
        98 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e023_e345),
        99 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c100),
        100 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c101),
        101 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c102),
        102 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c103),
        103 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c104),
        104 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c105),
        105 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c106),
        106 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c107),
        107 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c108),
        108 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c109),
        109 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e123),
        110 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e124),
        111 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e125),
        112 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e134),
        113 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e135),
        114 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e145),
        115 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e234),
        116 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e235),
        117 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e245),
        118 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e024_e345),
        119 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c120),
        120 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c121),
        121 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c122),
        122 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c123),
        123 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c124),
        124 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c125),
        125 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c126),
        126 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c127),
        127 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c128),
        128 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c129),
        129 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e123),
        130 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e124),
        131 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e125),
        132 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e134),
        133 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e135),
        134 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e145),
        135 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e234),
        136 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e235),
        137 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e245),
        138 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e025_e345),
        139 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c140),
        140 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c141),
        141 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c142),
        142 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c143),
        143 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c144),
        144 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c145),
        145 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c146),
        146 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c147),
        147 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c148),
        148 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c149),
        149 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e123),
        150 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e124),
        151 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e125),
        152 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e134),
        153 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e135),
        154 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e145),
        155 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e234),
        156 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e235),
        157 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e245),
        158 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e034_e345),
        159 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c160),
        160 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c161),
        161 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c162),
        162 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c163),
        163 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c164),
        164 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c165),
        165 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c166),
        166 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c167),
        167 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c168),
        168 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c169),
        169 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e123),
        170 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e124),
        171 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e125),
        172 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e134),
        173 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e135),
        174 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e145),
        175 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e234),
        176 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e235),
        177 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e245),
        178 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e035_e345),
        179 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c180),
        180 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c181),
        181 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c182),
        182 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c183),
        183 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c184),
        184 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c185),
        185 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c186),
        186 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c187),
        187 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c188),
        188 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, c189),
        189 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e123),
        190 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e124),
        191 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e125),
        192 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e134),
        193 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e135),
        194 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e145),
        195 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e234),
        196 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e235),
        197 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e245),
        198 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPlaneCoefs, e045_e345),
        199 * size
    );
    let zero = pga5d::MotorOnPlaneCoefs::default();
    assert!([
        zero.c0,
        zero.c1,
        zero.c2,
        zero.c3,
        zero.c4,
        zero.c5,
        zero.c6,
        zero.c7,
        zero.c8,
        zero.c9,
        zero.e012_e123,
        zero.e012_e124,
        zero.e012_e125,
        zero.e012_e134,
        zero.e012_e135,
        zero.e012_e145,
        zero.e012_e234,
        zero.e012_e235,
        zero.e012_e245,
        zero.e012_e345,
        zero.c20,
        zero.c21,
        zero.c22,
        zero.c23,
        zero.c24,
        zero.c25,
        zero.c26,
        zero.c27,
        zero.c28,
        zero.c29,
        zero.e013_e123,
        zero.e013_e124,
        zero.e013_e125,
        zero.e013_e134,
        zero.e013_e135,
        zero.e013_e145,
        zero.e013_e234,
        zero.e013_e235,
        zero.e013_e245,
        zero.e013_e345,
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
        zero.e014_e123,
        zero.e014_e124,
        zero.e014_e125,
        zero.e014_e134,
        zero.e014_e135,
        zero.e014_e145,
        zero.e014_e234,
        zero.e014_e235,
        zero.e014_e245,
        zero.e014_e345,
        zero.c60,
        zero.c61,
        zero.c62,
        zero.c63,
        zero.c64,
        zero.c65,
        zero.c66,
        zero.c67,
        zero.c68,
        zero.c69,
        zero.e015_e123,
        zero.e015_e124,
        zero.e015_e125,
        zero.e015_e134,
        zero.e015_e135,
        zero.e015_e145,
        zero.e015_e234,
        zero.e015_e235,
        zero.e015_e245,
        zero.e015_e345,
        zero.c80,
        zero.c81,
        zero.c82,
        zero.c83,
        zero.c84,
        zero.c85,
        zero.c86,
        zero.c87,
        zero.c88,
        zero.c89,
        zero.e023_e123,
        zero.e023_e124,
        zero.e023_e125,
        zero.e023_e134,
        zero.e023_e135,
        zero.e023_e145,
        zero.e023_e234,
        zero.e023_e235,
        zero.e023_e245,
        zero.e023_e345,
        zero.c100,
        zero.c101,
        zero.c102,
        zero.c103,
        zero.c104,
        zero.c105,
        zero.c106,
        zero.c107,
        zero.c108,
        zero.c109,
        zero.e024_e123,
        zero.e024_e124,
        zero.e024_e125,
        zero.e024_e134,
        zero.e024_e135,
        zero.e024_e145,
        zero.e024_e234,
        zero.e024_e235,
        zero.e024_e245,
        zero.e024_e345,
        zero.c120,
        zero.c121,
        zero.c122,
        zero.c123,
        zero.c124,
        zero.c125,
        zero.c126,
        zero.c127,
        zero.c128,
        zero.c129,
        zero.e025_e123,
        zero.e025_e124,
        zero.e025_e125,
        zero.e025_e134,
        zero.e025_e135,
        zero.e025_e145,
        zero.e025_e234,
        zero.e025_e235,
        zero.e025_e245,
        zero.e025_e345,
        zero.c140,
        zero.c141,
        zero.c142,
        zero.c143,
        zero.c144,
        zero.c145,
        zero.c146,
        zero.c147,
        zero.c148,
        zero.c149,
        zero.e034_e123,
        zero.e034_e124,
        zero.e034_e125,
        zero.e034_e134,
        zero.e034_e135,
        zero.e034_e145,
        zero.e034_e234,
        zero.e034_e235,
        zero.e034_e245,
        zero.e034_e345,
        zero.c160,
        zero.c161,
        zero.c162,
        zero.c163,
        zero.c164,
        zero.c165,
        zero.c166,
        zero.c167,
        zero.c168,
        zero.c169,
        zero.e035_e123,
        zero.e035_e124,
        zero.e035_e125,
        zero.e035_e134,
        zero.e035_e135,
        zero.e035_e145,
        zero.e035_e234,
        zero.e035_e235,
        zero.e035_e245,
        zero.e035_e345,
        zero.c180,
        zero.c181,
        zero.c182,
        zero.c183,
        zero.c184,
        zero.c185,
        zero.c186,
        zero.c187,
        zero.c188,
        zero.c189,
        zero.e045_e123,
        zero.e045_e124,
        zero.e045_e125,
        zero.e045_e134,
        zero.e045_e135,
        zero.e045_e145,
        zero.e045_e234,
        zero.e045_e235,
        zero.e045_e245,
        zero.e045_e345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_point_coefs_is_an_array_of_its_30_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::MotorOnPointCoefs>(), 30 * size);
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e01234),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e01235),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e01245),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e01345),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e02345),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01234_e12345),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e01234),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e01235),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e01245),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e01345),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e02345),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01235_e12345),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e01234),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e01235),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e01245),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e01345),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e02345),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01245_e12345),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e01234),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e01235),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e01245),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e01345),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e02345),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e01345_e12345),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e01234),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e01235),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e01245),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e01345),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e02345),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnPointCoefs, e02345_e12345),
        29 * size
    );
    let zero = pga5d::MotorOnPointCoefs::default();
    assert!([
        zero.e01234_e01234,
        zero.e01234_e01235,
        zero.e01234_e01245,
        zero.e01234_e01345,
        zero.e01234_e02345,
        zero.e01234_e12345,
        zero.e01235_e01234,
        zero.e01235_e01235,
        zero.e01235_e01245,
        zero.e01235_e01345,
        zero.e01235_e02345,
        zero.e01235_e12345,
        zero.e01245_e01234,
        zero.e01245_e01235,
        zero.e01245_e01245,
        zero.e01245_e01345,
        zero.e01245_e02345,
        zero.e01245_e12345,
        zero.e01345_e01234,
        zero.e01345_e01235,
        zero.e01345_e01245,
        zero.e01345_e01345,
        zero.e01345_e02345,
        zero.e01345_e12345,
        zero.e02345_e01234,
        zero.e02345_e01235,
        zero.e02345_e01245,
        zero.e02345_e01345,
        zero.e02345_e02345,
        zero.e02345_e12345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_space_coefs_is_an_array_of_its_175_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::MotorOnSpaceCoefs>(), 175 * size);
    assert_eq!(core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e01), 0);
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e02),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e03),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e04),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e05),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e12),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e13),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e14),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e15),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e23),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e24),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e25),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e34),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e35),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e01_e45),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e01),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e02),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e03),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e04),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e05),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e12),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e13),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e14),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e15),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e23),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e24),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e25),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e34),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e35),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e02_e45),
        29 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e01),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e02),
        31 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e03),
        32 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e04),
        33 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e05),
        34 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e12),
        35 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e13),
        36 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e14),
        37 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e15),
        38 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e23),
        39 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e24),
        40 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e25),
        41 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e34),
        42 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e35),
        43 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e03_e45),
        44 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e01),
        45 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e02),
        46 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e03),
        47 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e04),
        48 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e05),
        49 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e12),
        50 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e13),
        51 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e14),
        52 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e15),
        53 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e23),
        54 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e24),
        55 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e25),
        56 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e34),
        57 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e35),
        58 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e04_e45),
        59 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e01),
        60 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e02),
        61 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e03),
        62 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e04),
        63 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e05),
        64 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e12),
        65 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e13),
        66 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e14),
        67 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e15),
        68 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e23),
        69 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e24),
        70 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e25),
        71 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e34),
        72 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e35),
        73 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e05_e45),
        74 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e12),
        75 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e13),
        76 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e14),
        77 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e15),
        78 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e23),
        79 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e24),
        80 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e25),
        81 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e34),
        82 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e35),
        83 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e12_e45),
        84 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e12),
        85 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e13),
        86 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e14),
        87 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e15),
        88 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e23),
        89 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e24),
        90 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e25),
        91 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e34),
        92 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e35),
        93 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e13_e45),
        94 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e12),
        95 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e13),
        96 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e14),
        97 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e15),
        98 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e23),
        99 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e24),
        100 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e25),
        101 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e34),
        102 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e35),
        103 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e14_e45),
        104 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e12),
        105 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e13),
        106 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e14),
        107 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e15),
        108 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e23),
        109 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e24),
        110 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e25),
        111 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e34),
        112 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e35),
        113 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e15_e45),
        114 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e12),
        115 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e13),
        116 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e14),
        117 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e15),
        118 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e23),
        119 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e24),
        120 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e25),
        121 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e34),
        122 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e35),
        123 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e23_e45),
        124 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e12),
        125 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e13),
        126 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e14),
        127 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e15),
        128 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e23),
        129 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e24),
        130 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e25),
        131 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e34),
        132 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e35),
        133 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e24_e45),
        134 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e12),
        135 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e13),
        136 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e14),
        137 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e15),
        138 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e23),
        139 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e24),
        140 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e25),
        141 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e34),
        142 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e35),
        143 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e25_e45),
        144 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e12),
        145 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e13),
        146 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e14),
        147 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e15),
        148 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e23),
        149 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e24),
        150 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e25),
        151 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e34),
        152 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e35),
        153 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e34_e45),
        154 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e12),
        155 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e13),
        156 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e14),
        157 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e15),
        158 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e23),
        159 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e24),
        160 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e25),
        161 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e34),
        162 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e35),
        163 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e35_e45),
        164 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e12),
        165 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e13),
        166 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e14),
        167 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e15),
        168 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e23),
        169 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e24),
        170 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e25),
        171 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e34),
        172 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e35),
        173 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnSpaceCoefs, e45_e45),
        174 * size
    );
    let zero = pga5d::MotorOnSpaceCoefs::default();
    assert!([
        zero.e01_e01,
        zero.e01_e02,
        zero.e01_e03,
        zero.e01_e04,
        zero.e01_e05,
        zero.e01_e12,
        zero.e01_e13,
        zero.e01_e14,
        zero.e01_e15,
        zero.e01_e23,
        zero.e01_e24,
        zero.e01_e25,
        zero.e01_e34,
        zero.e01_e35,
        zero.e01_e45,
        zero.e02_e01,
        zero.e02_e02,
        zero.e02_e03,
        zero.e02_e04,
        zero.e02_e05,
        zero.e02_e12,
        zero.e02_e13,
        zero.e02_e14,
        zero.e02_e15,
        zero.e02_e23,
        zero.e02_e24,
        zero.e02_e25,
        zero.e02_e34,
        zero.e02_e35,
        zero.e02_e45,
        zero.e03_e01,
        zero.e03_e02,
        zero.e03_e03,
        zero.e03_e04,
        zero.e03_e05,
        zero.e03_e12,
        zero.e03_e13,
        zero.e03_e14,
        zero.e03_e15,
        zero.e03_e23,
        zero.e03_e24,
        zero.e03_e25,
        zero.e03_e34,
        zero.e03_e35,
        zero.e03_e45,
        zero.e04_e01,
        zero.e04_e02,
        zero.e04_e03,
        zero.e04_e04,
        zero.e04_e05,
        zero.e04_e12,
        zero.e04_e13,
        zero.e04_e14,
        zero.e04_e15,
        zero.e04_e23,
        zero.e04_e24,
        zero.e04_e25,
        zero.e04_e34,
        zero.e04_e35,
        zero.e04_e45,
        zero.e05_e01,
        zero.e05_e02,
        zero.e05_e03,
        zero.e05_e04,
        zero.e05_e05,
        zero.e05_e12,
        zero.e05_e13,
        zero.e05_e14,
        zero.e05_e15,
        zero.e05_e23,
        zero.e05_e24,
        zero.e05_e25,
        zero.e05_e34,
        zero.e05_e35,
        zero.e05_e45,
        zero.e12_e12,
        zero.e12_e13,
        zero.e12_e14,
        zero.e12_e15,
        zero.e12_e23,
        zero.e12_e24,
        zero.e12_e25,
        zero.e12_e34,
        zero.e12_e35,
        zero.e12_e45,
        zero.e13_e12,
        zero.e13_e13,
        zero.e13_e14,
        zero.e13_e15,
        zero.e13_e23,
        zero.e13_e24,
        zero.e13_e25,
        zero.e13_e34,
        zero.e13_e35,
        zero.e13_e45,
        zero.e14_e12,
        zero.e14_e13,
        zero.e14_e14,
        zero.e14_e15,
        zero.e14_e23,
        zero.e14_e24,
        zero.e14_e25,
        zero.e14_e34,
        zero.e14_e35,
        zero.e14_e45,
        zero.e15_e12,
        zero.e15_e13,
        zero.e15_e14,
        zero.e15_e15,
        zero.e15_e23,
        zero.e15_e24,
        zero.e15_e25,
        zero.e15_e34,
        zero.e15_e35,
        zero.e15_e45,
        zero.e23_e12,
        zero.e23_e13,
        zero.e23_e14,
        zero.e23_e15,
        zero.e23_e23,
        zero.e23_e24,
        zero.e23_e25,
        zero.e23_e34,
        zero.e23_e35,
        zero.e23_e45,
        zero.e24_e12,
        zero.e24_e13,
        zero.e24_e14,
        zero.e24_e15,
        zero.e24_e23,
        zero.e24_e24,
        zero.e24_e25,
        zero.e24_e34,
        zero.e24_e35,
        zero.e24_e45,
        zero.e25_e12,
        zero.e25_e13,
        zero.e25_e14,
        zero.e25_e15,
        zero.e25_e23,
        zero.e25_e24,
        zero.e25_e25,
        zero.e25_e34,
        zero.e25_e35,
        zero.e25_e45,
        zero.e34_e12,
        zero.e34_e13,
        zero.e34_e14,
        zero.e34_e15,
        zero.e34_e23,
        zero.e34_e24,
        zero.e34_e25,
        zero.e34_e34,
        zero.e34_e35,
        zero.e34_e45,
        zero.e35_e12,
        zero.e35_e13,
        zero.e35_e14,
        zero.e35_e15,
        zero.e35_e23,
        zero.e35_e24,
        zero.e35_e25,
        zero.e35_e34,
        zero.e35_e35,
        zero.e35_e45,
        zero.e45_e12,
        zero.e45_e13,
        zero.e45_e14,
        zero.e45_e15,
        zero.e45_e23,
        zero.e45_e24,
        zero.e45_e25,
        zero.e45_e34,
        zero.e45_e35,
        zero.e45_e45
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_unit_point_coefs_is_an_array_of_its_30_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga5d::MotorOnUnitPointCoefs>(),
        30 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_e01234),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_e01235),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_e01245),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_e01345),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_e02345),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01234_1),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_e01234),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_e01235),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_e01245),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_e01345),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_e02345),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01235_1),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_e01234),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_e01235),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_e01245),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_e01345),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_e02345),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01245_1),
        17 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_e01234),
        18 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_e01235),
        19 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_e01245),
        20 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_e01345),
        21 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_e02345),
        22 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e01345_1),
        23 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_e01234),
        24 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_e01235),
        25 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_e01245),
        26 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_e01345),
        27 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_e02345),
        28 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga5d::MotorOnUnitPointCoefs, e02345_1),
        29 * size
    );
    let zero = pga5d::MotorOnUnitPointCoefs::default();
    assert!([
        zero.e01234_e01234,
        zero.e01234_e01235,
        zero.e01234_e01245,
        zero.e01234_e01345,
        zero.e01234_e02345,
        zero.e01234_1,
        zero.e01235_e01234,
        zero.e01235_e01235,
        zero.e01235_e01245,
        zero.e01235_e01345,
        zero.e01235_e02345,
        zero.e01235_1,
        zero.e01245_e01234,
        zero.e01245_e01235,
        zero.e01245_e01245,
        zero.e01245_e01345,
        zero.e01245_e02345,
        zero.e01245_1,
        zero.e01345_e01234,
        zero.e01345_e01235,
        zero.e01345_e01245,
        zero.e01345_e01345,
        zero.e01345_e02345,
        zero.e01345_1,
        zero.e02345_e01234,
        zero.e02345_e01235,
        zero.e02345_e01245,
        zero.e02345_e01345,
        zero.e02345_e02345,
        zero.e02345_1
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn plane_is_an_array_of_its_20_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Plane>(), 20 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e012), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e013), size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e014), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e015), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e023), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e024), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e025), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e034), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e035), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e045), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e123), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e124), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e125), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e134), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e135), 14 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e145), 15 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e234), 16 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e235), 17 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e245), 18 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Plane, e345), 19 * size);
    let zero = pga5d::Plane::default();
    assert!([
        zero.e012, zero.e013, zero.e014, zero.e015, zero.e023, zero.e024, zero.e025, zero.e034,
        zero.e035, zero.e045, zero.e123, zero.e124, zero.e125, zero.e134, zero.e135, zero.e145,
        zero.e234, zero.e235, zero.e245, zero.e345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn point_is_an_array_of_its_6_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Point>(), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e01234), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e01235), size);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e01245), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e01345), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e02345), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Point, e12345), 5 * size);
    let zero = pga5d::Point::default();
    assert!([
        zero.e01234,
        zero.e01235,
        zero.e01245,
        zero.e01345,
        zero.e02345,
        zero.e12345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn pseudoscalar_is_an_array_of_its_1_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Pseudoscalar>(), size);
    assert_eq!(core::mem::offset_of!(pga5d::Pseudoscalar, e012345), 0);
    let zero = pga5d::Pseudoscalar::default();
    assert!([zero.e012345].iter().all(|v| *v == 0.0));
}

#[test]
fn rotor_is_an_array_of_its_16_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Rotor>(), 16 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, s), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e12), size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e13), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e14), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e15), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e23), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e24), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e25), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e34), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e35), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e45), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e1234), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e1235), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e1245), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e1345), 14 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Rotor, e2345), 15 * size);
    let zero = pga5d::Rotor::default();
    assert!([
        zero.s, zero.e12, zero.e13, zero.e14, zero.e15, zero.e23, zero.e24, zero.e25, zero.e34,
        zero.e35, zero.e45, zero.e1234, zero.e1235, zero.e1245, zero.e1345, zero.e2345
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn space_is_an_array_of_its_15_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Space>(), 15 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e01), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e02), size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e03), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e04), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e05), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e12), 5 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e13), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e14), 7 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e15), 8 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e23), 9 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e24), 10 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e25), 11 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e34), 12 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e35), 13 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Space, e45), 14 * size);
    let zero = pga5d::Space::default();
    assert!([
        zero.e01, zero.e02, zero.e03, zero.e04, zero.e05, zero.e12, zero.e13, zero.e14, zero.e15,
        zero.e23, zero.e24, zero.e25, zero.e34, zero.e35, zero.e45
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn translator_is_an_array_of_its_6_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga5d::Translator>(), 6 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, s), 0);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, e01), size);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, e02), 2 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, e03), 3 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, e04), 4 * size);
    assert_eq!(core::mem::offset_of!(pga5d::Translator, e05), 5 * size);
    let zero = pga5d::Translator::default();
    assert!([zero.s, zero.e01, zero.e02, zero.e03, zero.e04, zero.e05]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
#[should_panic]
fn motor_on_unit_point_batch_checks_lengths() {
    let short = [pga5d::Point::default(); 2];
    let mut out = [pga5d::Point::default(); 3];
    pga5d::motor_on_unit_point_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_hyperplane_batch_checks_lengths() {
    let short = [pga5d::Hyperplane::default(); 2];
    let mut out = [pga5d::Hyperplane::default(); 3];
    pga5d::motor_on_hyperplane_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_space_batch_checks_lengths() {
    let short = [pga5d::Space::default(); 2];
    let mut out = [pga5d::Space::default(); 3];
    pga5d::motor_on_space_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_plane_batch_checks_lengths() {
    let short = [pga5d::Plane::default(); 2];
    let mut out = [pga5d::Plane::default(); 3];
    pga5d::motor_on_plane_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_line_batch_checks_lengths() {
    let short = [pga5d::Line::default(); 2];
    let mut out = [pga5d::Line::default(); 3];
    pga5d::motor_on_line_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_point_batch_checks_lengths() {
    let short = [pga5d::Point::default(); 2];
    let mut out = [pga5d::Point::default(); 3];
    pga5d::motor_on_point_batch(pga5d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_direction_batch_checks_lengths() {
    let short = [pga5d::Direction::default(); 2];
    let mut out = [pga5d::Direction::default(); 3];
    pga5d::motor_on_direction_batch(pga5d::Motor::default(), &short, &mut out);
}
