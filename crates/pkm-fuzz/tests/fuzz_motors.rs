//! Fuzz of pkm-motors: motor data sheets, transmissions and ball screws, drive chains at
//! adversarial motions, duty cycles, sizing, electric energy, payload margins, catalogues
//! from edited TOML and CSV text. Each call: no panic, no hang, finite-or-error.

use pkm_fuzz::strategies::{float, floats, near, positive, small_size};
use pkm_fuzz::{check, config};
use pkm_motors::catalogue::files::EMBEDDED_TOML;
use pkm_motors::{
    Actuator, BallScrew, Catalogue, DriveChain, DutyCycle, ElectricSpec, Motor, MotorSpec,
    SizingCriteria, Transmission, payload_margin, power_growth_rate, size,
};
use proptest::prelude::*;

/// A data sheet near motor M3 (MPP0923D) of Table 3.13, with an electric model.
fn motor_spec() -> impl Strategy<Value = MotorSpec> {
    (
        prop::array::uniform6(positive()),
        prop::array::uniform4(positive()),
        0_u32..4,
    )
        .prop_map(|(m, e, phases)| MotorSpec {
            name: "fuzz".into(),
            rated_speed: m[0] * 500.0,
            max_speed: m[0] * 600.0,
            continuous_torque: m[1],
            peak_torque: m[2] * 3.0,
            rotor_inertia: m[3] * 1e-4,
            rated_power: m[4] * 1000.0,
            voltage: Some(m[5] * 100.0),
            electric: Some(ElectricSpec {
                torque_constant: e[0],
                back_emf_constant: e[1],
                resistance: e[2],
                inductance: e[3] * 1e-3,
                phases,
            }),
            source: "fuzz".into(),
        })
}

/// A duty cycle of `n` samples: increasing times, adversarial velocities, accelerations and
/// forces.
fn cycle() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>)> {
    small_size(12).prop_flat_map(|n| {
        (
            prop::collection::vec(positive(), n).prop_map(|steps| {
                steps
                    .iter()
                    .scan(0.0, |t, dt| {
                        let now = *t;
                        *t += dt;
                        Some(now)
                    })
                    .collect::<Vec<f64>>()
            }),
            prop::collection::vec(float(), n),
            prop::collection::vec(float(), n),
            prop::collection::vec(float(), n),
        )
    })
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn motors_and_drives(
        spec in motor_spec(),
        ratio in near(4.0 / 3.0),
        efficiency in near(0.9),
        lead in near(0.025),
        motion in prop::array::uniform3(float()),
        omega in float(),
    ) {
        let s = spec.clone();
        check("Motor::new", &spec, move || {
            Motor::new(s).map(|m| (m.rated_speed(), m.peak_torque(), m.electric().cloned()))
        })?;
        check("Transmission::belt", &(ratio, efficiency), move || {
            Transmission::belt(ratio, efficiency).map(|t| (t.ratio(), t.efficiency(), t.inertia()))
        })?;
        check("BallScrew::with_lead", &lead, move || {
            BallScrew::orthoglide().with_lead(lead).map(|b| (b.transmission_factor(), b.inertia(), b.friction_force()))
        })?;
        let Ok(motor) = Motor::new(spec.clone()) else { return Ok(()) };
        let Ok(belt) = Transmission::belt(ratio, efficiency) else { return Ok(()) };
        let Ok(screw) = BallScrew::orthoglide().with_lead(lead) else { return Ok(()) };
        let input = (&spec, ratio, efficiency, lead);
        let (m, b, s) = (motor.clone(), belt.clone(), screw.clone());
        check("DriveChain::new", &input, move || {
            DriveChain::new(m, b, Actuator::Linear(s))
                .map(|c| (c.reflected_inertia(), c.load_inertia(), c.kinematic_ratio()))
        })?;
        let Ok(chain) = DriveChain::new(motor, belt, Actuator::Linear(screw)) else { return Ok(()) };
        let c = chain.clone();
        check("DriveChain::motor_state", &(input, motion), move || {
            c.motor_state(motion[0], motion[1], motion[2])
        })?;
        let c = chain.clone();
        check("DriveChain::output_speed", &(input, omega), move || {
            let v = c.output_speed(omega);
            if omega.is_finite() { Ok(v) } else { Err("non-finite input") }
        })?;
    }

    #[test]
    fn duty_cycles_sizing_and_energy((t, v, a, f) in cycle(), factor in positive()) {
        let input = (t.clone(), v.clone(), a.clone(), f.clone());
        let i = input.clone();
        check("DutyCycle::new", &input, move || {
            DutyCycle::new(i.0, i.1, i.2, i.3).map(|c| c.duration())
        })?;
        let Ok(cycle) = DutyCycle::new(t, v, a, f) else { return Ok(()) };
        let m3 = || -> pkm_motors::Result<DriveChain> {
            let motor = Catalogue::embedded()?.motor("MPP0923D")?.clone();
            DriveChain::new(motor, Transmission::belt(4.0 / 3.0, 1.0)?, Actuator::Linear(BallScrew::orthoglide()))
        };
        let c = cycle.clone();
        check("size", &(&input, factor), move || {
            let criteria = SizingCriteria { inertia_factor: factor, ..SizingCriteria::default() };
            size("M3", &m3()?, &[c], &criteria)
        })?;
        // `DriveChain::demand` cannot fail: its overflows are reported by `size` and
        // `electric_energy`, which use it
        check("DriveChain::electric_energy", &input, move || m3()?.electric_energy(&cycle))?;
    }

    #[test]
    fn payload(
        rated in positive(),
        mass in floats(positive(), 6),
        power in floats(positive(), 6),
    ) {
        let input = (rated, mass.clone(), power.clone());
        let (m, p) = (mass.clone(), power.clone());
        check("power_growth_rate", &input, move || power_growth_rate(&m, &p))?;
        check("payload_margin", &input, move || {
            // documented: the margin is +-inf when the power does not grow with the mass
            payload_margin(rated, &mass, &power)
                .map(|m| (m.base_power, m.rate, (m.rate > 0.0).then_some(m.extra_mass)))
        })?;
    }

    /// Edits of the embedded catalogue: a number replaced by an adversarial one, or any text.
    #[test]
    fn catalogue_text(at in any::<usize>(), len in 0_usize..8, value in float(), junk in "[ -~]{0,8}", numeric in any::<bool>()) {
        let text = EMBEDDED_TOML;
        let mut start = at % (text.len() + 1);
        while !text.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = (start + len).min(text.len());
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let with = if numeric { format!("{value:e}") } else { junk };
        let edited = format!("{}{}{}", &text[..start], with, &text[end..]);
        let input = (start, end, with);
        let csv = edited.clone();
        check("Catalogue::from_toml_str", &input, move || {
            Catalogue::from_toml_str(&edited).map(|c| {
                c.entries().iter().map(|e| e.motor().spec().clone()).collect::<Vec<_>>()
            })
        })?;
        check("Catalogue::from_csv_str", &input, move || Catalogue::from_csv_str(&csv).map(|c| c.entries().len()))?;
    }
}
