//! The crate's ABI as the manifest describes it (written by pgagen): every type is a
//! `#[repr(C)]` array of its fields in blade order, Copy and Default (zero).

#[test]
fn direction_is_an_array_of_its_2_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Direction>(), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Direction, e01), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Direction, e20), size);
    let zero = pga2d::Direction::default();
    assert!([zero.e01, zero.e20].iter().all(|v| *v == 0.0));
}

#[test]
fn flector_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Flector>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Flector, e0), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Flector, e1), size);
    assert_eq!(core::mem::offset_of!(pga2d::Flector, e2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Flector, e012), 3 * size);
    let zero = pga2d::Flector::default();
    assert!([zero.e0, zero.e1, zero.e2, zero.e012]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn line_is_an_array_of_its_3_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Line>(), 3 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Line, e0), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Line, e1), size);
    assert_eq!(core::mem::offset_of!(pga2d::Line, e2), 2 * size);
    let zero = pga2d::Line::default();
    assert!([zero.e0, zero.e1, zero.e2].iter().all(|v| *v == 0.0));
}

#[test]
fn motor_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Motor>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Motor, s), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Motor, e01), size);
    assert_eq!(core::mem::offset_of!(pga2d::Motor, e20), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Motor, e12), 3 * size);
    let zero = pga2d::Motor::default();
    assert!([zero.s, zero.e01, zero.e20, zero.e12]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn motor_on_direction_coefs_is_an_array_of_its_2_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga2d::MotorOnDirectionCoefs>(),
        2 * size
    );
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnDirectionCoefs, c0), 0);
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnDirectionCoefs, c1),
        size
    );
    let zero = pga2d::MotorOnDirectionCoefs::default();
    assert!([zero.c0, zero.c1].iter().all(|v| *v == 0.0));
}

#[test]
fn motor_on_line_coefs_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::MotorOnLineCoefs>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnLineCoefs, e0_e1), 0);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnLineCoefs, e0_e2), size);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnLineCoefs, c2), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnLineCoefs, c3), 3 * size);
    let zero = pga2d::MotorOnLineCoefs::default();
    assert!([zero.e0_e1, zero.e0_e2, zero.c2, zero.c3]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn motor_on_point_coefs_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::MotorOnPointCoefs>(), 4 * size);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnPointCoefs, c0), 0);
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnPointCoefs, c1), size);
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnPointCoefs, e01_e12),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnPointCoefs, e20_e12),
        3 * size
    );
    let zero = pga2d::MotorOnPointCoefs::default();
    assert!([zero.c0, zero.c1, zero.e01_e12, zero.e20_e12]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn motor_on_unit_point_coefs_is_an_array_of_its_4_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(
        core::mem::size_of::<pga2d::MotorOnUnitPointCoefs>(),
        4 * size
    );
    assert_eq!(core::mem::offset_of!(pga2d::MotorOnUnitPointCoefs, c0), 0);
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnUnitPointCoefs, c1),
        size
    );
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnUnitPointCoefs, e01_1),
        2 * size
    );
    assert_eq!(
        core::mem::offset_of!(pga2d::MotorOnUnitPointCoefs, e20_1),
        3 * size
    );
    let zero = pga2d::MotorOnUnitPointCoefs::default();
    assert!([zero.c0, zero.c1, zero.e01_1, zero.e20_1]
        .iter()
        .all(|v| *v == 0.0));
}

#[test]
fn multivector_is_an_array_of_its_8_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Multivector>(), 8 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, s), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e0), size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e1), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e2), 3 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e01), 4 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e20), 5 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e12), 6 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Multivector, e012), 7 * size);
    let zero = pga2d::Multivector::default();
    assert!(
        [zero.s, zero.e0, zero.e1, zero.e2, zero.e01, zero.e20, zero.e12, zero.e012]
            .iter()
            .all(|v| *v == 0.0)
    );
}

#[test]
fn point_is_an_array_of_its_3_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Point>(), 3 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Point, e01), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Point, e20), size);
    assert_eq!(core::mem::offset_of!(pga2d::Point, e12), 2 * size);
    let zero = pga2d::Point::default();
    assert!([zero.e01, zero.e20, zero.e12].iter().all(|v| *v == 0.0));
}

#[test]
fn pseudoscalar_is_an_array_of_its_1_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Pseudoscalar>(), size);
    assert_eq!(core::mem::offset_of!(pga2d::Pseudoscalar, e012), 0);
    let zero = pga2d::Pseudoscalar::default();
    assert!([zero.e012].iter().all(|v| *v == 0.0));
}

#[test]
fn rotor_is_an_array_of_its_2_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Rotor>(), 2 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Rotor, s), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Rotor, e12), size);
    let zero = pga2d::Rotor::default();
    assert!([zero.s, zero.e12].iter().all(|v| *v == 0.0));
}

#[test]
fn translator_is_an_array_of_its_3_fields() {
    let size = core::mem::size_of::<f64>();
    assert_eq!(core::mem::size_of::<pga2d::Translator>(), 3 * size);
    assert_eq!(core::mem::offset_of!(pga2d::Translator, s), 0);
    assert_eq!(core::mem::offset_of!(pga2d::Translator, e01), size);
    assert_eq!(core::mem::offset_of!(pga2d::Translator, e20), 2 * size);
    let zero = pga2d::Translator::default();
    assert!([zero.s, zero.e01, zero.e20].iter().all(|v| *v == 0.0));
}

#[test]
#[should_panic]
fn motor_on_unit_point_batch_checks_lengths() {
    let short = [pga2d::Point::default(); 2];
    let mut out = [pga2d::Point::default(); 3];
    pga2d::motor_on_unit_point_batch(pga2d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_line_batch_checks_lengths() {
    let short = [pga2d::Line::default(); 2];
    let mut out = [pga2d::Line::default(); 3];
    pga2d::motor_on_line_batch(pga2d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_point_batch_checks_lengths() {
    let short = [pga2d::Point::default(); 2];
    let mut out = [pga2d::Point::default(); 3];
    pga2d::motor_on_point_batch(pga2d::Motor::default(), &short, &mut out);
}

#[test]
#[should_panic]
fn motor_on_direction_batch_checks_lengths() {
    let short = [pga2d::Direction::default(); 2];
    let mut out = [pga2d::Direction::default(); 3];
    pga2d::motor_on_direction_batch(pga2d::Motor::default(), &short, &mut out);
}
