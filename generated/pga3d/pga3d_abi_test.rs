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
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c0), 0);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c1),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c2),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c3),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c4),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c5),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c6),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c7),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnDirectionCoefs, c8),
        8 * size
    );
    let zero = pga3d::MotorOnDirectionCoefs::default();
    assert!(
        [zero.c0, zero.c1, zero.c2, zero.c3, zero.c4, zero.c5, zero.c6, zero.c7, zero.c8]
            .iter()
            .all(|v| *v == 0.0)
    );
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
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnLineCoefs, c9), 9 * size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c10),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c11),
        11 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c12),
        12 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c13),
        13 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c14),
        14 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c15),
        15 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c16),
        16 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnLineCoefs, c17),
        17 * size
    );
    let zero = pga3d::MotorOnLineCoefs::default();
    assert!([
        zero.c0, zero.c1, zero.c2, zero.c3, zero.c4, zero.c5, zero.c6, zero.c7, zero.c8, zero.c9,
        zero.c10, zero.c11, zero.c12, zero.c13, zero.c14, zero.c15, zero.c16, zero.c17
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_plane_coefs_is_an_array_of_its_12_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::MotorOnPlaneCoefs>(), 12 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c1), size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c2),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c3),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c4),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c5),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c6),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c7),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c8),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c9),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c10),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPlaneCoefs, c11),
        11 * size
    );
    let zero = pga3d::MotorOnPlaneCoefs::default();
    assert!([
        zero.c0, zero.c1, zero.c2, zero.c3, zero.c4, zero.c5, zero.c6, zero.c7, zero.c8, zero.c9,
        zero.c10, zero.c11
    ]
    .iter()
    .all(|v| *v == 0.0));
}

#[test]
fn motor_on_point_coefs_is_an_array_of_its_12_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga3d::MotorOnPointCoefs>(), 12 * size);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPointCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnPointCoefs, c1), size);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c2),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c3),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c4),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c5),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c6),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c7),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c8),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c9),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c10),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnPointCoefs, c11),
        11 * size
    );
    let zero = pga3d::MotorOnPointCoefs::default();
    assert!([
        zero.c0, zero.c1, zero.c2, zero.c3, zero.c4, zero.c5, zero.c6, zero.c7, zero.c8, zero.c9,
        zero.c10, zero.c11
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
    assert_eq!(core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c0), 0);
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c1),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c2),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c3),
        3 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c4),
        4 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c5),
        5 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c6),
        6 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c7),
        7 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c8),
        8 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c9),
        9 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c10),
        10 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga3d::MotorOnUnitPointCoefs, c11),
        11 * size
    );
    let zero = pga3d::MotorOnUnitPointCoefs::default();
    assert!([
        zero.c0, zero.c1, zero.c2, zero.c3, zero.c4, zero.c5, zero.c6, zero.c7, zero.c8, zero.c9,
        zero.c10, zero.c11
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
