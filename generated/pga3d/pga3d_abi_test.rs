//! The crate's ABI as the manifest describes it (written by pgagen): every type is a
//! `#[repr(C)]` array of its fields in blade order, Copy and Default (zero).

#[test]
fn direction_is_an_array_of_its_3_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Direction>(), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Direction, e032), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Direction, e013), size);
    assert_eq!(core::mem::offset_of!(pga3d::Direction, e021), 2 * size);
    let zero = pga3d::Direction::default();
    assert!([zero.e032, zero.e013, zero.e021].iter().all(|v| *v == 0.0));
}

#[test]
fn flector_is_an_array_of_its_8_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Flector>(), 8 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e1), size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e123), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e032), 5 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e013), 6 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Flector, e021), 7 * size);
    let zero = pga3d::Flector::default();
    assert!(
        [zero.e0, zero.e1, zero.e2, zero.e3, zero.e123, zero.e032, zero.e013, zero.e021]
            .iter()
            .all(|v| *v == 0.0)
    );
}

#[test]
fn line_is_an_array_of_its_6_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Line>(), 6 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e23), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e31), size);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e12), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e01), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e02), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Line, e03), 5 * size);
    let zero = pga3d::Line::default();
    assert!([zero.e23, zero.e31, zero.e12, zero.e01, zero.e02, zero.e03]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn motor_is_an_array_of_its_8_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Motor>(), 8 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, s), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e23), size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e31), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e12), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e01), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e02), 5 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e03), 6 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Motor, e0123), 7 * size);
    let zero = pga3d::Motor::default();
    assert!(
        [zero.s, zero.e23, zero.e31, zero.e12, zero.e01, zero.e02, zero.e03, zero.e0123]
            .iter()
            .all(|v| *v == 0.0)
    );
}

#[test]
fn motor_on_direction_coefs_is_an_array_of_its_9_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga3d::MotorOnDirectionCoefs>(),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e032_e032),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e032_e013),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e032_e021),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e013_e032),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e013_e013),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e013_e021),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e021_e032),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e021_e013),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, e021_e021),
        8 * size
    );
    let zero = pga3d::MotorOnDirectionCoefs::default();
    assert!([
        zero.e032_e032,
        zero.e032_e013,
        zero.e032_e021,
        zero.e013_e032,
        zero.e013_e013,
        zero.e013_e021,
        zero.e021_e032,
        zero.e021_e013,
        zero.e021_e021
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_line_coefs_is_an_array_of_its_18_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::MotorOnLineCoefs>(), 18 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c1), size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c4), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c5), 5 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c6), 6 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c7), 7 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c8), 8 * size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e01_e23),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e01_e31),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e01_e12),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e02_e23),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e02_e31),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e02_e12),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e03_e23),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e03_e31),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, e03_e12),
        17 * size
    );
    let zero = pga3d::MotorOnLineCoefs::default();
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
        zero.e01_e23,
        zero.e01_e31,
        zero.e01_e12,
        zero.e02_e23,
        zero.e02_e31,
        zero.e02_e12,
        zero.e03_e23,
        zero.e03_e31,
        zero.e03_e12
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_plane_coefs_is_an_array_of_its_12_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::MotorOnPlaneCoefs>(), 12 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e0_e1), 0);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e0_e2), size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e0_e3),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e1_e1),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e1_e2),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e1_e3),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e2_e1),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e2_e2),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e2_e3),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e3_e1),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e3_e2),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, e3_e3),
        11 * size
    );
    let zero = pga3d::MotorOnPlaneCoefs::default();
    assert!([
        zero.e0_e1, zero.e0_e2, zero.e0_e3, zero.e1_e1, zero.e1_e2, zero.e1_e3, zero.e2_e1,
        zero.e2_e2, zero.e2_e3, zero.e3_e1, zero.e3_e2, zero.e3_e3
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_point_coefs_is_an_array_of_its_12_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::MotorOnPointCoefs>(), 12 * size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e032_e123),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e032_e032),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e032_e013),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e032_e021),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e013_e123),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e013_e032),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e013_e013),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e013_e021),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e021_e123),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e021_e032),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e021_e013),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, e021_e021),
        11 * size
    );
    let zero = pga3d::MotorOnPointCoefs::default();
    assert!([
        zero.e032_e123,
        zero.e032_e032,
        zero.e032_e013,
        zero.e032_e021,
        zero.e013_e123,
        zero.e013_e032,
        zero.e013_e013,
        zero.e013_e021,
        zero.e021_e123,
        zero.e021_e032,
        zero.e021_e013,
        zero.e021_e021
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_unit_point_coefs_is_an_array_of_its_12_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga3d::MotorOnUnitPointCoefs>(),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e032_e032),
        0
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e032_e013),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e032_e021),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e032_1),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e013_e032),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e013_e013),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e013_e021),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e013_1),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e021_e032),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e021_e013),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e021_e021),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, e021_1),
        11 * size
    );
    let zero = pga3d::MotorOnUnitPointCoefs::default();
    assert!([
        zero.e032_e032,
        zero.e032_e013,
        zero.e032_e021,
        zero.e032_1,
        zero.e013_e032,
        zero.e013_e013,
        zero.e013_e021,
        zero.e013_1,
        zero.e021_e032,
        zero.e021_e013,
        zero.e021_e021,
        zero.e021_1
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn multivector_is_an_array_of_its_16_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Multivector>(), 16 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e1), size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e3), 3 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, s), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e23), 5 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e31), 6 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e12), 7 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e01), 8 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e02), 9 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e03), 10 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e0123), 11 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e123), 12 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e032), 13 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e013), 14 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Multivector, e021), 15 * size);
    let zero = pga3d::Multivector::default();
    assert!([
        zero.e0, zero.e1, zero.e2, zero.e3, zero.s, zero.e23, zero.e31, zero.e12, zero.e01,
        zero.e02, zero.e03, zero.e0123, zero.e123, zero.e032, zero.e013, zero.e021
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn plane_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Plane>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Plane, e0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Plane, e1), size);
    assert_eq!(core::mem::offset_of!(pga3d::Plane, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Plane, e3), 3 * size);
    let zero = pga3d::Plane::default();
    assert!([zero.e0, zero.e1, zero.e2, zero.e3]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn point_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Point>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Point, e123), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Point, e032), size);
    assert_eq!(core::mem::offset_of!(pga3d::Point, e013), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Point, e021), 3 * size);
    let zero = pga3d::Point::default();
    assert!([zero.e123, zero.e032, zero.e013, zero.e021]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn pseudoscalar_is_an_array_of_its_1_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Pseudoscalar>(), size);
    assert_eq!(core::mem::offset_of!(pga3d::Pseudoscalar, e0123), 0);
    let zero = pga3d::Pseudoscalar::default();
    assert!([zero.e0123].iter().all(|v| *v == 0.0));
}

#[test]
fn rotor_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Rotor>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Rotor, s), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Rotor, e23), size);
    assert_eq!(core::mem::offset_of!(pga3d::Rotor, e31), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Rotor, e12), 3 * size);
    let zero = pga3d::Rotor::default();
    assert!([zero.s, zero.e23, zero.e31, zero.e12]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn translator_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::Translator>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Translator, s), 0);
    assert_eq!(core::mem::offset_of!(pga3d::Translator, e01), size);
    assert_eq!(core::mem::offset_of!(pga3d::Translator, e02), 2 * size);
    assert_eq!(core::mem::offset_of!(pga3d::Translator, e03), 3 * size);
    let zero = pga3d::Translator::default();
    assert!([zero.s, zero.e01, zero.e02, zero.e03]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
#[should_panic]
fn motor_on_unit_point_batch_checks_lengths() {
    let short = [pga3d::Point::default(); 2];
    let mut out = [pga3d::Point::default(); 3];
    pga3d::motor_on_unit_point_batch(pga3d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_plane_batch_checks_lengths() {
    let short = [pga3d::Plane::default(); 2];
    let mut out = [pga3d::Plane::default(); 3];
    pga3d::motor_on_plane_batch(pga3d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_line_batch_checks_lengths() {
    let short = [pga3d::Line::default(); 2];
    let mut out = [pga3d::Line::default(); 3];
    pga3d::motor_on_line_batch(pga3d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_point_batch_checks_lengths() {
    let short = [pga3d::Point::default(); 2];
    let mut out = [pga3d::Point::default(); 3];
    pga3d::motor_on_point_batch(pga3d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_direction_batch_checks_lengths() {
    let short = [pga3d::Direction::default(); 2];
    let mut out = [pga3d::Direction::default(); 3];
    pga3d::motor_on_direction_batch(pga3d::Motor::default(), &short, &mut out);
}
