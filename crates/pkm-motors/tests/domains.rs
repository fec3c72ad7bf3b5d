//! The domains of motor and drive parameters (issue 19): a data sheet or a transmission with a
//! value outside its domain is refused naming the value, so that no sizing reports infinite or
//! NaN margins; the catalogue's motors and the domains' edges are accepted.

use pkm_motors::{
    Catalogue, ElectricSpec, Motor, MotorSpec, MotorsError, TORQUE_DOMAIN_NM, Transmission,
    TransmissionKind, TransmissionSpec,
};

/// The name of the parameter a result refuses.
fn refused<T: std::fmt::Debug>(r: Result<T, MotorsError>) -> &'static str {
    match r {
        Err(MotorsError::InvalidParameter { name, .. }) => name,
        other => panic!("not refused as a parameter: {other:?}"),
    }
}

fn m3() -> MotorSpec {
    Catalogue::embedded()
        .unwrap()
        .motor("MPP0923D")
        .unwrap()
        .spec()
        .clone()
}

/// Valid electric constants.
fn electric_spec() -> ElectricSpec {
    ElectricSpec {
        torque_constant: 0.45,
        back_emf_constant: 0.15,
        resistance: 1.2,
        inductance: 2e-3,
        phases: 3,
    }
}

#[test]
fn motor_values_outside_their_domains_are_refused_naming_them() {
    let edit = |f: fn(&mut MotorSpec)| {
        let mut s = m3();
        f(&mut s);
        refused(Motor::new(s))
    };
    assert_eq!(edit(|s| s.continuous_torque = 1e300), "continuous_torque");
    assert_eq!(edit(|s| s.peak_torque = 1e300), "peak_torque");
    assert_eq!(edit(|s| s.continuous_torque = 1e-300), "continuous_torque");
    assert_eq!(
        edit(|s| {
            s.continuous_torque = 2e6;
            s.peak_torque = 3e6;
        }),
        "continuous_torque"
    );
    assert_eq!(edit(|s| s.max_speed = 1e300), "max_speed");
    assert_eq!(edit(|s| s.rated_speed = 1e-300), "rated_speed");
    assert_eq!(edit(|s| s.rotor_inertia = 1e-300), "rotor_inertia");
    assert_eq!(edit(|s| s.rotor_inertia = 1e300), "rotor_inertia");
    assert_eq!(edit(|s| s.rated_power = f64::MAX), "rated_power");
    assert_eq!(edit(|s| s.voltage = Some(1e9)), "voltage");
    let electric = |f: fn(&mut ElectricSpec)| {
        let mut s = m3();
        let mut e = electric_spec();
        f(&mut e);
        s.electric = Some(e);
        refused(Motor::new(s))
    };
    let untouched = Motor::new(MotorSpec {
        electric: Some(electric_spec()),
        ..m3()
    });
    assert!(untouched.is_ok(), "{untouched:?}");
    assert_eq!(electric(|e| e.torque_constant = 1e300), "torque_constant");
    assert_eq!(
        electric(|e| e.back_emf_constant = 1e-300),
        "back_emf_constant"
    );
    assert_eq!(electric(|e| e.resistance = 1e300), "resistance");
    assert_eq!(electric(|e| e.inductance = f64::INFINITY), "inductance");
}

#[test]
fn transmission_inertias_outside_their_domain_are_refused() {
    let spec = |inertia| TransmissionSpec {
        kind: TransmissionKind::Gearbox,
        ratio: 5.0,
        efficiency: 0.9,
        inertia,
    };
    assert_eq!(refused(Transmission::new(spec(1e300))), "inertia");
    assert_eq!(refused(Transmission::new(spec(-1e-9))), "inertia");
    assert!(Transmission::new(spec(0.0)).is_ok());
    assert!(Transmission::new(spec(1e3)).is_ok());
}

#[test]
fn the_catalogue_and_the_domain_edges_are_accepted() {
    let catalogue = Catalogue::embedded().unwrap();
    assert!(!catalogue.entries().is_empty());
    for entry in catalogue.entries() {
        let m = entry.motor();
        assert!(Motor::new(m.spec().clone()).is_ok(), "{}", entry.name());
    }
    let (lo, hi) = TORQUE_DOMAIN_NM;
    let mut s = m3();
    s.continuous_torque = lo;
    assert!(Motor::new(s.clone()).is_ok());
    s.continuous_torque = hi;
    s.peak_torque = hi;
    assert!(Motor::new(s).is_ok());
}
