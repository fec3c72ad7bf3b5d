//! Drive chain mapping and the electric model (eqs. 3.21-3.22, 4.4-4.11, 4.23): hand
//! computations, analytic cases, a second integration method and power balance.

use pkm_motors::electric::{energy, power};
use pkm_motors::{
    Actuator, BallScrew, BallScrewSpec, Catalogue, DriveChain, DutyCycle, ElectricConstants,
    ElectricSpec, InertiaReflection, Motor, MotorsError, Regeneration, Transmission,
    TransmissionKind, TransmissionSpec,
};
use proptest::prelude::*;

fn m3() -> Motor {
    Catalogue::embedded()
        .unwrap()
        .motor("MPP0923D")
        .unwrap()
        .clone()
}

fn sanyo() -> Motor {
    Catalogue::embedded()
        .unwrap()
        .motor("P30B06040D")
        .unwrap()
        .clone()
}

fn consts(r: f64, l: f64) -> ElectricConstants {
    ElectricConstants::new(ElectricSpec {
        torque_constant: 0.45,
        back_emf_constant: 0.15,
        resistance: r,
        inductance: l,
        phases: 3,
    })
    .unwrap()
}

/// M3, belt eta = 2 (90 %), Orthoglide screw; xdot = 1 m/s, xddot = 2 m/s^2.
#[test]
fn motor_torque_by_hand() {
    let chain = DriveChain::new(
        m3(),
        Transmission::belt(2.0, 0.9).unwrap(),
        Actuator::Linear(BallScrew::orthoglide()),
    )
    .unwrap();
    let v = std::f64::consts::TAU / 0.025;
    let i_mr = 1.13e-4 + 2.4145e-4 / 4.0; // eq. (3.21), I_bs of Table 3.12
    assert!((chain.reflected_inertia() - i_mr).abs() < 1e-8);
    let inertia = i_mr * 2.0 * v * 2.0;
    // motoring: 300 N through the screw (85 %), plus 0.5 N m friction, through the belt
    let s = chain.motor_state(1.0, 2.0, 300.0).unwrap();
    let expected = (300.0 / (v * 0.85) + 0.5) / (2.0 * 0.9) + inertia;
    assert!(
        (s.torque - expected).abs() < 1e-4 * expected,
        "{} {expected}",
        s.torque
    );
    assert!((s.speed - 2.0 * v).abs() < 1e-12);
    // generating: the load back-drives the screw; friction still opposes the motion
    let s = chain.motor_state(1.0, 0.0, -300.0).unwrap();
    let expected = (-300.0 * 0.85 / v + 0.5) * 0.9 / 2.0;
    assert!(
        (s.torque - expected).abs() < 1e-9,
        "{} {expected}",
        s.torque
    );
    // eq. (3.22) conventions: M_a = (eta v)^2 I_mr against v^2 I_mr
    let thesis = chain
        .clone()
        .with_inertia_reflection(InertiaReflection::ThesisEq322);
    assert!((chain.actuator_inertia() / thesis.actuator_inertia() - 4.0).abs() < 1e-12);
    let in_force = chain.with_inertia_reflection(InertiaReflection::InForce);
    assert_eq!(in_force.actuator_inertia(), 0.0);
}

#[test]
fn invalid_drive_parameters_are_typed_errors() {
    let spec = BallScrew::orthoglide().spec().clone();
    // 1e-310 and 1e154: beyond the length domain, the transmission factor or the inertia
    // overflowed inside `Ok` (found by the fuzz suite)
    for lead in [0.0, -0.01, f64::NAN, 1e-310, 1e154] {
        assert!(matches!(
            BallScrew::new(BallScrewSpec {
                lead,
                ..spec.clone()
            }),
            Err(MotorsError::InvalidParameter { name: "lead", .. })
        ));
    }
    for ratio in [0.0, -2.0, 1e308, 1e-300, f64::NAN] {
        assert!(matches!(
            Transmission::belt(ratio, 0.9),
            Err(MotorsError::InvalidParameter { name: "ratio", .. })
        ));
    }
    assert!(matches!(
        Transmission::new(TransmissionSpec {
            kind: TransmissionKind::Gearbox,
            ratio: 10.0,
            efficiency: 0.9,
            inertia: -1e-6
        }),
        Err(MotorsError::InvalidParameter {
            name: "inertia",
            ..
        })
    ));
    assert!(matches!(
        Transmission::belt(2.0, 1.2),
        Err(MotorsError::InvalidParameter {
            name: "efficiency",
            ..
        })
    ));
    let mut s = m3().spec().clone();
    s.rotor_inertia = 0.0;
    assert!(matches!(
        Motor::new(s),
        Err(MotorsError::InvalidParameter {
            name: "rotor_inertia",
            ..
        })
    ));
    assert!(matches!(
        DriveChain::new(
            m3(),
            Transmission::direct(),
            Actuator::Rotary { load_inertia: -1.0 }
        ),
        Err(MotorsError::InvalidParameter {
            name: "load_inertia",
            ..
        })
    ));
}

#[test]
fn energy_without_electric_constants_is_an_error() {
    let chain = DriveChain::new(
        m3(),
        Transmission::direct(),
        Actuator::Rotary { load_inertia: 0.0 },
    )
    .unwrap();
    let cycle = DutyCycle::new(vec![0.0, 1.0], vec![1.0; 2], vec![0.0; 2], vec![1.0; 2]).unwrap();
    assert_eq!(
        chain.electric_energy(&cycle).unwrap_err(),
        MotorsError::MissingElectricConstants {
            motor: "MPP0923D".into()
        }
    );
}

/// Holding a torque at zero speed costs `phases * R I^2 T`, in both regeneration modes.
#[test]
fn holding_torque_costs_joule_losses() {
    let c = sanyo().require_electric().unwrap().clone();
    let (tau, t_end) = (1.0, 2.0);
    let e = energy(&c, &[0.0, 0.5, t_end], &[tau; 3], &[0.0; 3]).unwrap();
    let i = tau / c.torque_constant();
    let expected = 3.0 * c.resistance() * i * i * t_end;
    assert!((e.recovered() - expected).abs() < 1e-12 * expected);
    assert!((e.dissipated() - expected).abs() < 1e-12 * expected);
    assert_eq!(e.inductive, 0.0);
    assert_eq!(e.electromotive, 0.0);
}

/// A lossless drive conserves power: with R = L = 0, phases K_e = K_t, efficiencies 1 and no
/// friction, the electric power equals the motor shaft power, which equals the actuator power
/// with the drive inertia (energy-consistent reflection) at every instant; over a motion from
/// rest to speed against a constant force, the energy is `F dx + M_a v^2 / 2`.
#[test]
fn lossless_drive_conserves_power() {
    let mut spec = sanyo().spec().clone();
    spec.electric = Some(ElectricSpec {
        resistance: 0.0,
        inductance: 0.0,
        ..spec.electric.unwrap()
    });
    let motor = Motor::new(spec).unwrap();
    let c = motor.require_electric().unwrap().clone();
    let screw = BallScrew::new(BallScrewSpec {
        friction_torque: 0.0,
        efficiency: 1.0,
        ..BallScrew::orthoglide().spec().clone()
    })
    .unwrap();
    let chain = DriveChain::new(
        motor,
        Transmission::belt(1.5, 1.0).unwrap(),
        Actuator::Linear(screw),
    )
    .unwrap();
    // x = a t^2 / 2 up to t_end: constant acceleration, so the piecewise-linear speed is exact
    let (a, f, t_end, n) = (3.0, 40.0, 0.5, 11);
    let cycle = DutyCycle::sample(t_end, n, |t| a * t, |_| a, |_| f).unwrap();
    let d = chain.demand(&cycle);
    for i in 0..n {
        let p = power(&c, d.torque[i], d.speed[i], 0.0).unwrap().total;
        assert!((p - d.motor_power[i]).abs() < 1e-9 * (1.0 + p.abs()));
        assert!((d.motor_power[i] - d.actuator_power[i]).abs() < 1e-9 * (1.0 + p.abs()));
    }
    let e = chain.electric_energy(&cycle).unwrap();
    let v_end = a * t_end;
    let expected = f * a * t_end * t_end / 2.0 + 0.5 * chain.actuator_inertia() * v_end * v_end;
    assert!(
        (e.recovered() - expected).abs() < 1e-9 * expected,
        "{} {expected}",
        e.recovered()
    );
    assert_eq!(e.regenerated, 0.0);
}

/// The inductive term integrates to zero over a periodic current (and to `L (I_T^2 - I_0^2)/2`
/// in general, whatever the sampling).
#[test]
fn inductive_energy_over_a_periodic_current() {
    let c = consts(1.0, 5e-3);
    let n = 64;
    let t: Vec<f64> = (0..=n).map(|k| k as f64 / n as f64).collect();
    let tau: Vec<f64> = t
        .iter()
        .map(|&s| 2.0 * (std::f64::consts::TAU * s).sin() + 0.5)
        .collect();
    let e = energy(&c, &t, &tau, &vec![10.0; n + 1]).unwrap();
    assert!(e.inductive.abs() < 1e-15, "{}", e.inductive);
}

/// Integrating `max(P_T, 0)` never gives less than the signed integral of eq. (4.10).
fn series() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>)> {
    (2usize..12)
        .prop_flat_map(|n| {
            (
                prop::collection::vec(0.01f64..0.5, n),
                prop::collection::vec(-5.0f64..5.0, n),
                prop::collection::vec(-300.0f64..300.0, n),
            )
        })
        .prop_map(|(dt, tau, omega)| {
            let mut t = vec![0.0];
            for h in &dt[1..] {
                t.push(t[t.len() - 1] + h);
            }
            (t, tau, omega)
        })
}

/// Independent check of the exact integrals: a fine trapezoid over the linear interpolants,
/// with the instantaneous powers of [`power`].
fn trapezoid(c: &ElectricConstants, t: &[f64], tau: &[f64], omega: &[f64]) -> [f64; 4] {
    let mut acc = [0.0; 4];
    let m = 4000;
    for k in 0..t.len() - 1 {
        let h = t[k + 1] - t[k];
        let tau_dot = (tau[k + 1] - tau[k]) / h;
        let p = |s: f64| {
            let u = s / h;
            power(
                c,
                tau[k] + u * (tau[k + 1] - tau[k]),
                omega[k] + u * (omega[k + 1] - omega[k]),
                tau_dot,
            )
            .unwrap()
        };
        for j in 0..m {
            let (a, b) = (p(h * j as f64 / m as f64), p(h * (j + 1) as f64 / m as f64));
            let w = 0.5 * h / m as f64;
            acc[0] += w * (a.joule + b.joule);
            acc[1] += w * (a.inductive + b.inductive);
            acc[2] += w * (a.electromotive + b.electromotive);
            acc[3] += w * (a.total.max(0.0) + b.total.max(0.0));
        }
    }
    acc
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(
        std::env::var("PROPTEST_CASES").ok().and_then(|c| c.parse().ok()).unwrap_or(48)
    ))]

    #[test]
    fn dissipated_never_below_recovered((t, tau, omega) in series()) {
        let e = energy(&consts(1.3, 3e-3), &t, &tau, &omega).unwrap();
        prop_assert!(e.regenerated >= 0.0);
        prop_assert!(e.dissipated() >= e.recovered());
        prop_assert!(e.joule >= 0.0);
        prop_assert_eq!(e.total(Regeneration::Recovered), e.recovered());
    }

    #[test]
    fn exact_integrals_match_a_fine_trapezoid((t, tau, omega) in series()) {
        let c = consts(1.3, 3e-3);
        let e = energy(&c, &t, &tau, &omega).unwrap();
        let [j, l, em, pos] = trapezoid(&c, &t, &tau, &omega);
        let scale = 1.0 + j.abs() + em.abs() + pos.abs();
        prop_assert!((e.joule - j).abs() < 1e-6 * scale, "joule {} {}", e.joule, j);
        prop_assert!((e.inductive - l).abs() < 1e-6 * scale);
        prop_assert!((e.electromotive - em).abs() < 1e-6 * scale);
        prop_assert!((e.dissipated() - pos).abs() < 1e-5 * scale, "pos {} {}", e.dissipated(), pos);
    }

    /// A periodic inertial cycle does no net mechanical work, so the dissipated-mode energy is
    /// at least the Joule losses (the issue's "dissipated mode never returns less than the
    /// Joule losses"; it does not hold for a cycle that is net braking).
    #[test]
    fn periodic_inertial_cycle_costs_at_least_joule(
        amp in prop::collection::vec(-50.0f64..50.0, 3),
        n in 16usize..64,
    ) {
        let c = consts(1.3, 3e-3);
        let w = std::f64::consts::TAU;
        let j = 1e-3;
        let t: Vec<f64> = (0..=n).map(|k| k as f64 / n as f64).collect();
        let omega: Vec<f64> = t.iter().map(|&s| {
            amp.iter().enumerate().map(|(h, a)| a * ((h + 1) as f64 * w * s).sin()).sum()
        }).collect();
        // torque of the discrete motion (central differences): its work over the interpolant
        // telescopes to 0 over the period
        let tau: Vec<f64> = (0..=n)
            .map(|k| {
                let (a, b) = (if k == 0 { n - 1 } else { k - 1 }, if k == n { 1 } else { k + 1 });
                j * (omega[b] - omega[a]) * n as f64 / 2.0
            })
            .collect();
        let e = energy(&c, &t, &tau, &omega).unwrap();
        prop_assert!(e.inductive.abs() < 1e-9 * (1.0 + e.joule));
        prop_assert!(e.dissipated() >= e.joule - 1e-6 * (1.0 + e.electromotive.abs()),
            "dissipated {} joule {} emf {}", e.dissipated(), e.joule, e.electromotive);
    }
}

#[test]
fn energy_adds_over_motors() {
    let c = consts(1.0, 0.0);
    let a = energy(&c, &[0.0, 1.0], &[1.0, 1.0], &[0.0, 0.0]).unwrap();
    let b = energy(&c, &[0.0, 1.0], &[2.0, 2.0], &[0.0, 0.0]).unwrap();
    let total: pkm_motors::EnergyBreakdown = [a, b].into_iter().sum(); // eq. (4.11)
    assert!((total.recovered() - a.recovered() - b.recovered()).abs() < 1e-12);
}

#[test]
fn public_types_are_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<pkm_motors::Catalogue>();
    check::<DriveChain>();
    check::<DutyCycle>();
    check::<pkm_motors::SelectionReport>();
    check::<MotorsError>();
}

/// Two reductions in series: ratios and efficiencies multiply; the second stage's
/// motor-side inertia is seen through the first ratio (`/eta_1^2`), eq. (3.21)'s reflection.
#[test]
fn transmissions_in_series() {
    let gear = Transmission::new(TransmissionSpec {
        kind: TransmissionKind::Gearbox,
        ratio: 5.0,
        efficiency: 0.9,
        inertia: 4e-4,
    })
    .unwrap();
    let belt = Transmission::new(TransmissionSpec {
        kind: TransmissionKind::Belt,
        ratio: 2.0,
        efficiency: 0.95,
        inertia: 1e-4,
    })
    .unwrap();
    let s = belt.then(&gear);
    assert_eq!(s.kind(), TransmissionKind::Series);
    assert!((s.ratio() - 10.0).abs() < 1e-12);
    assert!((s.efficiency() - 0.855).abs() < 1e-12);
    assert!((s.inertia() - (1e-4 + 4e-4 / 4.0)).abs() < 1e-15);
}
