//! Reference values for the Python tests, computed through the Rust API directly (not through
//! the bindings' code): `cargo run -p pkm-py --example reference_values > FILE.json`.
//!
//! Writes, as JSON, the inverse kinematics, Jacobians and `1/kappa` of the thesis mechanisms
//! and of described mechanisms at fixed poses, the 3-PRR stiffness and accuracy indices,
//! the inverse dynamics of the 3-PRR and the Orthoglide along a few samples, the assessment
//! of 3-PRR designs, the evaluation and assessment of designs of described families (the
//! 3-RRR and the Orthoglide of `examples/mechanisms/*_stiffness.toml`) and the evaluation of
//! Orthoglide placements. `crates/pkm-py/tests` compares
//! the bindings with them to 1e-12.

use std::path::Path;

use pkm::design::described::{DescribedFamily, DesignParameter};
use pkm::design::{Prr3Study, Prr3StudyParams, Synthesis};
use pkm::dynamics::{InverseDynamics, MotionState, OrthoglideDynamics, Prr3Dynamics, Prr3Masses};
use pkm::kinematics::{
    ChainMechanism, ChainModel, Mechanism, Orthoglide, Prr3, SphericalWrist, Vector, WorkingMode,
    inverse_condition_number,
};
use pkm::pathplace::Placement;
use pkm::pathplace::orthoglide::{FEED_RATE, orthoglide_3axis_rectangle};
use pkm::stiffness::Prr3Stiffness;
use serde_json::{Value, json};

type Error = Box<dyn std::error::Error>;

/// Row-major rows of a matrix.
fn rows<const R: usize, const C: usize>(m: &pkm::kinematics::na::SMatrix<f64, R, C>) -> Value {
    json!(
        (0..R)
            .map(|r| (0..C).map(|c| m[(r, c)]).collect::<Vec<_>>())
            .collect::<Vec<_>>()
    )
}

/// The kinematics of `m` at `poses` in `mode`: `null` values where it fails.
fn kinematics<const N: usize>(
    name: &str,
    path: Option<&str>,
    m: &impl Mechanism<N>,
    poses: &[[f64; N]],
    mode: u32,
) -> Value {
    let mode_ = WorkingMode(mode);
    let mut out = Vec::new();
    for p in poses {
        let x = Vector::<N>::from_column_slice(p);
        let r = m.inverse_kinematics(&x, mode_).and_then(|q| {
            let j = m.jacobian(&x, &q)?;
            let ic = inverse_condition_number(&m.normalized_jacobian(&x, &q)?);
            Ok((q, j, ic))
        });
        out.push(match r {
            Ok((q, j, ic)) => json!({
                "ok": true, "q": q.as_slice(), "jacobian": rows(&j), "inverse_condition": ic
            }),
            Err(e) => json!({ "ok": false, "error": e.to_string() }),
        });
    }
    let poses: Vec<&[f64]> = poses.iter().map(|p| p.as_slice()).collect();
    json!({ "name": name, "path": path, "mode": mode, "poses": poses, "rows": out })
}

/// Poses around `home`: home itself and offsets of `scale` along each coordinate and a
/// diagonal, plus one far out of reach.
fn around<const N: usize>(home: [f64; N], scale: f64) -> Vec<[f64; N]> {
    let mut poses = vec![home];
    for k in 0..N {
        let mut p = home;
        p[k] += scale;
        poses.push(p);
    }
    poses.push(std::array::from_fn(|k| {
        home[k] - 0.5 * scale * (k as f64 + 1.0)
    }));
    poses.push(std::array::from_fn(|k| home[k] + 100.0 * (k as f64 + 1.0)));
    poses
}

fn described<const N: usize>(
    root: &Path,
    file: &str,
    mode: u32,
    scale: f64,
) -> Result<Value, Error> {
    let model = ChainModel::from_toml_file(&root.join(file))?;
    let home: [f64; N] = std::array::from_fn(|k| model.home()[k]);
    let m = ChainMechanism::<N>::new(model)?;
    Ok(kinematics(file, Some(file), &m, &around(home, scale), mode))
}

/// The family of the description `file` over `parameters` `(name, lower, upper)` at `poses`
/// in `mode`: its spec, and `DescribedFamily::evaluate` and `Synthesis::assess` of each
/// design of `population` (`null` objectives and the error where the evaluation fails).
fn described_family<const N: usize>(
    root: &Path,
    file: &str,
    parameters: &[(&str, f64, f64)],
    poses: &[[f64; N]],
    mode: u32,
    population: &[Vec<f64>],
) -> Result<Value, Error> {
    let model = ChainModel::from_toml_file(&root.join(file))?;
    let family = Synthesis::new(DescribedFamily::<N>::new(
        model,
        parameters
            .iter()
            .map(|&(name, lower, upper)| DesignParameter::new(name, lower, upper))
            .collect(),
        poses.iter().map(|p| Vector::<N>::from(*p)).collect(),
        WorkingMode(mode),
    )?);
    let rows: Vec<Value> = population
        .iter()
        .map(|x| {
            let a = family.assess(x);
            let assess = json!({ "objectives": a.objectives, "constraints": a.constraints,
                                 "feasible": a.feasible, "infeasibility": a.infeasibility });
            match family.family().evaluate(x) {
                Ok((objectives, unreached)) => json!({
                    "ok": true, "objectives": objectives, "unreached": unreached,
                    "assess": assess }),
                Err(e) => json!({ "ok": false, "error": e.to_string(), "assess": assess }),
            }
        })
        .collect();
    let poses: Vec<&[f64]> = poses.iter().map(|p| p.as_slice()).collect();
    Ok(json!({
        "file": file, "parameters": parameters, "poses": poses, "mode": mode,
        "population": population, "rows": rows,
    }))
}

fn dynamics<D: InverseDynamics<3>>(
    d: &D,
    samples: &[[[f64; 3]; 3]],
    mode: u32,
) -> Result<Value, Error> {
    let mut out = Vec::new();
    for s in samples {
        let v = |a: [f64; 3]| Vector::<3>::from(a);
        let state = MotionState::from_operational(
            d.mechanism(),
            v(s[0]),
            v(s[1]),
            v(s[2]),
            WorkingMode(mode),
        )?;
        let e = d.evaluate(&state, &[])?;
        out.push(json!({
            "q": state.q().as_slice(), "qdot": state.qdot().as_slice(),
            "qddot": state.qddot().as_slice(), "actuator_forces": e.actuator_forces.as_slice(),
            "kinetic_energy": e.kinetic_energy, "potential_energy": e.potential_energy,
            "energy_rate": e.energy_rate, "external_power": e.external_power,
            "actuator_power": e.actuator_power(&state),
            "shaking_force": e.shaking_force.as_slice(),
            "linear_momentum": e.linear_momentum.as_slice(),
        }));
    }
    Ok(json!({ "mode": mode, "samples": samples, "rows": out }))
}

fn main() -> Result<(), Error> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    // design I of Table 2.4; the poses of the README example and of the stiffness doc example
    let prr3 = Prr3::new(1.412, 0.319, 0.620)?;
    let prr3_poses = [
        [0.05, -0.02, 1.0],
        [0.0, 0.0, 0.7],
        [0.1, 0.05, 1.2],
        [-0.08, 0.02, 1.4],
        [0.0, 0.0, 0.0],
    ];
    let ortho = Orthoglide::orthoglide_3axis()?;
    let ortho_poses = [
        [0.0, 0.0, 0.0],
        [0.01, 0.02, -0.03],
        [0.05, -0.04, 0.06],
        [-0.1, -0.1, -0.1],
        [1.0, 1.0, 1.0],
    ];
    let wrist = SphericalWrist::orthoglide();
    let wrist_poses = [[0.1, 0.2], [0.0, 0.0], [-0.4, 0.3], [1.0, -0.5]];
    let mechanisms = vec![
        kinematics("prr3", None, &prr3, &prr3_poses, 0),
        kinematics("prr3", None, &prr3, &prr3_poses, 5),
        kinematics("orthoglide_3axis", None, &ortho, &ortho_poses, 0),
        kinematics("wrist", None, &wrist, &wrist_poses, 0),
        described::<3>(&root, "examples/mechanisms/delta.toml", 0, 0.05)?,
        described::<3>(&root, "examples/mechanisms/prr3.toml", 0, 0.05)?,
        described::<2>(&root, "examples/mechanisms/wrist.toml", 1, 0.2)?,
        described::<6>(&root, "examples/mechanisms/gough_stewart.toml", 0, 0.02)?,
    ];

    let stiffness = Prr3Stiffness::thesis(prr3, 0.026, 0.023)?;
    let stiffness_rows: Vec<Value> = prr3_poses
        .iter()
        .map(|p| {
            let x = Vector::<3>::from(*p);
            let r = stiffness
                .stiffness_at(&x, WorkingMode(0))
                .and_then(|k| Ok((k, stiffness.planar_stiffness_at(&x, WorkingMode(0))?)));
            match r {
                Ok((k, s)) => json!({ "ok": true, "K": rows(&k), "k_xy_min": s.k_xy_min,
                                      "k_z": s.k_z, "k_phi_z": s.k_phi_z }),
                Err(e) => json!({ "ok": false, "error": e.to_string() }),
            }
        })
        .collect();

    let prr3_dyn = Prr3Dynamics::new(prr3, Prr3Masses::new(0.026, 0.023, 7850.0, 0.34)?)?;
    let prr3_samples = [
        [[0.05, -0.02, 1.0], [0.1, -0.2, 0.3], [1.0, 0.5, -2.0]],
        [[0.0, 0.0, 0.7], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]],
        [[0.1, 0.05, 1.2], [-0.3, 0.1, 0.0], [0.0, 2.0, 1.0]],
    ];
    let ortho_dyn = OrthoglideDynamics::orthoglide_3axis()?;
    let ortho_samples = [
        [[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.0, 0.0]],
        [[0.01, 0.02, -0.03], [0.2, -0.1, 0.3], [1.0, 2.0, -3.0]],
        [[0.05, -0.04, 0.06], [0.0, 0.0, 0.0], [5.0, 0.0, 0.0]],
    ];

    let study = Synthesis::new(Prr3Study::new(Prr3StudyParams::default())?);
    let designs = [
        [1.412, 0.319, 0.620, 0.026, 0.023], // design I, Table 2.4
        [1.0, 0.3, 0.6, 0.02, 0.02],
        [0.1, 0.1, 0.1, 0.01, 0.01],
        [2.0, 0.2, 0.3, 0.01, 0.01], // cannot be assembled: g1 > 0
    ];
    let design_rows: Vec<Value> = designs
        .iter()
        .map(|d| {
            let r = study.assess(d);
            let e = study.family().evaluate(d);
            json!({ "objectives": r.objectives, "constraints": r.constraints,
                    "feasible": r.feasible, "infeasibility": r.infeasibility,
                    "moving_mass": e.moving_mass, "workspace_radius": e.workspace_radius,
                    "home": e.home, "evaluate_constraints": e.constraints,
                    "evaluate_feasible": e.is_feasible() })
        })
        .collect();

    // the families of pkm.sweep.DESCRIBED (crates/pkm-py/python/pkm/sweep.py): designs at the
    // shipped values, inside the bounds, with a pose out of reach, and with a negative section
    // radius (an error)
    let described_families = vec![
        described_family::<3>(
            &root,
            "examples/mechanisms/rrr3_stiffness.toml",
            &[
                ("l2", 0.25, 0.35),
                ("r_1", 0.006, 0.014),
                ("r_2", 0.005, 0.012),
            ],
            &[[0.0, 0.0, 0.0], [0.03, -0.02, 0.1], [-0.02, 0.03, -0.1]],
            0,
            &[
                vec![0.3, 0.010, 0.008],
                vec![0.26, 0.007, 0.011],
                vec![0.34, 0.013, 0.006],
                vec![0.12, 0.010, 0.008],
                vec![0.3, -0.010, 0.008],
            ],
        )?,
        described_family::<3>(
            &root,
            "examples/mechanisms/orthoglide_stiffness.toml",
            &[("L", 0.28, 0.36), ("d", 0.06, 0.10), ("m_bar", 0.08, 0.16)],
            &[[0.0, 0.0, 0.0], [0.04, -0.03, 0.05], [-0.05, -0.05, -0.05]],
            0,
            &[
                vec![0.310, 0.080, 0.117],
                vec![0.29, 0.065, 0.09],
                vec![0.35, 0.095, 0.15],
                vec![0.310, 0.080, -0.117],
            ],
        )?,
    ];

    let placement = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE)?;
    let placements = [
        [0.0, 0.0, 0.0, 0.3],
        [0.07, 0.07, 0.07, 0.0],
        [-0.05, 0.02, 0.01, 1.2],
        [0.5, 0.5, 0.5, 0.0],
    ];
    let placement_rows: Vec<Value> = placements
        .iter()
        .map(|p| match placement.evaluate_free(p) {
            Ok(r) => json!({ "ok": true, "objectives": r.objectives(placement.regeneration()),
                             "constraints": r.constraints, "placement": r.placement,
                             "feasible": r.is_feasible() }),
            Err(e) => json!({ "ok": false, "error": e.to_string() }),
        })
        .collect();

    let out = json!({
        "mechanisms": mechanisms,
        "stiffness": { "mode": 0, "poses": prr3_poses, "rows": stiffness_rows },
        "dynamics": {
            "prr3": dynamics(&prr3_dyn, &prr3_samples, 0)?,
            "orthoglide_3axis": dynamics(&ortho_dyn, &ortho_samples, 0)?,
        },
        "design": { "population": designs, "rows": design_rows },
        "described_families": described_families,
        "placement": { "population": placements, "rows": placement_rows },
    });
    println!("{}", serde_json::to_string_pretty(&out)?);
    Ok(())
}
