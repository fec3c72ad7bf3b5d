//! A design synthesis on a described family (issue 15, item 4): NSGA-II over named parameters
//! of the 3-RRR description (`examples/mechanisms/rrr3_stiffness.toml`), objectives from the
//! same description. A tiny run gives a non-empty feasible front whose objectives equal direct
//! evaluations: the mass by hand (three legs of steel circular beams), the stiffness from the
//! chain model of the modified description.

use std::f64::consts::PI;
use std::path::PathBuf;

use pkm_design::Synthesis;
use pkm_design::described::{DescribedFamily, DesignParameter, described_mass};
use pkm_kinematics::chain::{ChainMechanism, ChainModel};
use pkm_kinematics::{Mechanism, WorkingMode, na::Vector3};
use pkm_stiffness::{ChainStiffness, StiffnessModel, stiffness_range};

fn rrr3() -> ChainModel {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/mechanisms/rrr3_stiffness.toml");
    ChainModel::from_toml_file(&path).unwrap()
}

fn family() -> DescribedFamily<3> {
    DescribedFamily::new(
        rrr3(),
        vec![
            DesignParameter::new("l2", 0.25, 0.35),
            DesignParameter::new("r_1", 0.006, 0.014),
            DesignParameter::new("r_2", 0.005, 0.012),
        ],
        vec![
            Vector3::zeros(),
            Vector3::new(0.03, -0.02, 0.1),
            Vector3::new(-0.02, 0.03, -0.1),
        ],
        WorkingMode(0),
    )
    .unwrap()
}

/// Three legs of steel (7850 kg/m^3) solid circular beams: arm, forearm, platform link.
fn mass_by_hand(l1: f64, l2: f64, r: f64, r_1: f64, r_2: f64, r_p: f64) -> f64 {
    3.0 * 7850.0 * PI * (r_1 * r_1 * l1 + r_2 * r_2 * l2 + r_p * r_p * r)
}

#[test]
fn the_mass_of_the_description_is_that_of_its_beams() {
    let mass = described_mass(&rrr3()).unwrap();
    let expected = mass_by_hand(0.25, 0.3, 0.15, 0.010, 0.008, 0.010);
    assert!(
        (mass / expected - 1.0).abs() < 1e-12,
        "{mass} vs {expected}"
    );
}

#[test]
fn a_tiny_run_gives_a_feasible_front_of_direct_evaluations() {
    let synthesis = Synthesis::new(family());
    let result = synthesis.run_nsga2(8, 3, 11).unwrap();
    assert!(!result.front.is_empty());
    let base = rrr3();
    for record in &result.front {
        assert!(record.feasible, "{record:?}");
        let [l2, r_1, r_2] = [record.x[0], record.x[1], record.x[2]];
        let mass = mass_by_hand(0.25, l2, 0.15, r_1, r_2, 0.010);
        assert!((record.objectives[0] / mass - 1.0).abs() < 1e-12);
        // the stiffness from the modified description, evaluated directly
        let model = base
            .with_parameter("l2", l2)
            .and_then(|m| m.with_parameter("r_1", r_1))
            .and_then(|m| m.with_parameter("r_2", r_2))
            .unwrap();
        let stiffness = ChainStiffness::new(ChainMechanism::<3>::new(model).unwrap()).unwrap();
        let worst = [
            Vector3::zeros(),
            Vector3::new(0.03, -0.02, 0.1),
            Vector3::new(-0.02, 0.03, -0.1),
        ]
        .iter()
        .map(|x| {
            let q = stiffness
                .robot()
                .inverse_kinematics(x, WorkingMode(0))
                .unwrap();
            let k = stiffness.cartesian_stiffness(x, &q).unwrap();
            stiffness_range(&k).unwrap().translational_min
        })
        .fold(f64::INFINITY, f64::min);
        assert!(
            (record.objectives[1] / worst - 1.0).abs() < 1e-12,
            "{} vs {worst}",
            record.objectives[1]
        );
    }
    // the front trades mass for stiffness: its lightest design is not its stiffest
    if result.front.len() > 1 {
        let lightest = result
            .front
            .iter()
            .min_by(|a, b| a.objectives[0].total_cmp(&b.objectives[0]))
            .unwrap();
        let stiffest = result
            .front
            .iter()
            .max_by(|a, b| a.objectives[1].total_cmp(&b.objectives[1]))
            .unwrap();
        assert!(lightest.objectives[1] <= stiffest.objectives[1]);
        assert!(lightest.objectives[0] <= stiffest.objectives[0]);
    }
}

#[test]
fn a_design_of_the_wrong_length_or_an_unknown_parameter_is_refused() {
    let family = family();
    assert!(family.model_of(&[0.3]).is_err());
    assert!(
        DescribedFamily::<3>::new(
            rrr3(),
            vec![DesignParameter::new("no_such", 0.0, 1.0)],
            vec![Vector3::zeros()],
            WorkingMode(0)
        )
        .is_err()
    );
}

#[test]
fn a_description_without_sections_a_missing_mode_or_another_dof_is_refused() {
    let pose = || vec![Vector3::zeros()];
    let params = || vec![DesignParameter::new("l2", 0.25, 0.35)];
    // rrr3.toml is the same 3-RRR without bodies: no section for the stiffness to read
    let bare = ChainModel::from_toml_file(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/mechanisms/rrr3.toml"),
    )
    .unwrap();
    let err = DescribedFamily::<3>::new(bare, params(), pose(), WorkingMode(0)).unwrap_err();
    assert!(
        matches!(
            err,
            pkm_design::DesignError::Stiffness(
                pkm_stiffness::StiffnessError::MissingSection { .. }
            )
        ),
        "{err}"
    );
    // the 3-RRR has 2^3 working modes: 0..8
    let err = DescribedFamily::<3>::new(rrr3(), params(), pose(), WorkingMode(8)).unwrap_err();
    assert!(err.to_string().contains("mode 8"), "{err}");
    assert!(DescribedFamily::<3>::new(rrr3(), params(), pose(), WorkingMode(7)).is_ok());
    // a planar description is not a family of 6 operational coordinates
    assert!(
        DescribedFamily::<6>::new(
            rrr3(),
            params(),
            vec![pkm_kinematics::Vector::<6>::zeros()],
            WorkingMode(0)
        )
        .is_err()
    );
}

/// `described_mass` and the bodies of `ChainDynamics` weigh the same bodies: on every shipped
/// description with bodies (`*_dynamics.toml`, `*_stiffness.toml`), the design objective
/// equals the dynamics' moving mass (links, both bars of each parallelogram, platform links
/// and platform).
#[test]
fn the_described_mass_is_the_moving_mass_of_the_chain_dynamics() {
    use pkm_dynamics::{ChainDynamics, DynamicsError, Gravity};
    let folder = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../examples/mechanisms");
    let mut files: Vec<PathBuf> = std::fs::read_dir(&folder)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            name.ends_with("_dynamics.toml") || name.ends_with("_stiffness.toml")
        })
        .collect();
    files.sort();
    assert!(files.len() >= 7, "{files:?}");
    for file in &files {
        let model = ChainModel::from_toml_file(file).unwrap();
        let mass = described_mass(&model).unwrap();
        match ChainDynamics::<3>::new(ChainMechanism::new(model).unwrap(), Gravity::zero()) {
            Ok(dynamics) => {
                let moving = dynamics.moving_mass();
                assert!(mass > 0.0, "{}", file.display());
                assert!(
                    (mass / moving - 1.0).abs() < 1e-12,
                    "{}: described_mass {mass} kg, moving_mass {moving} kg",
                    file.display()
                );
            }
            Err(DynamicsError::NoInertia { .. }) => assert_eq!(mass, 0.0, "{}", file.display()),
            Err(other) => panic!("{}: {other}", file.display()),
        }
    }
}
