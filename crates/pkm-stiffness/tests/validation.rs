//! The VJM-against-MSA contract check (issue 15, item 5): it passes for every shipped
//! description with sections, and fails on deliberately broken models (a beam with the wrong
//! section in one path, a wrong actuator spring in the other).

use std::path::PathBuf;

use pkm_kinematics::Vector;
use pkm_kinematics::chain::{ChainMechanism, ChainModel, MechanismDescription};
use pkm_stiffness::validation::{chain_vjm_against_msa, sample_configurations, vjm_against_msa};
use pkm_stiffness::{ChainStiffness, StiffnessModel};

const SHIPPED: [&str; 3] = ["prr3_stiffness", "orthoglide_stiffness", "rrr3_stiffness"];

fn text(name: &str) -> String {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("../../examples/mechanisms/{name}.toml"));
    std::fs::read_to_string(path).unwrap()
}

fn model(text: &str) -> ChainStiffness<3> {
    let model = ChainModel::new(MechanismDescription::from_toml_str(text).unwrap()).unwrap();
    ChainStiffness::new(ChainMechanism::new(model).unwrap()).unwrap()
}

fn cases() -> usize {
    pkm_kinematics::validation::property_cases(12) as usize
}

#[test]
fn vjm_equals_msa_for_every_shipped_description() {
    for name in SHIPPED {
        let stiffness = model(&text(name));
        let configurations = sample_configurations(stiffness.robot(), cases(), 0.15, 21);
        assert!(
            configurations.len() >= cases() / 2,
            "{name}: {}",
            configurations.len()
        );
        let report = chain_vjm_against_msa(&stiffness, &configurations, 1e-9).unwrap();
        assert!(report.passed(), "{name}: {report:?}");
        // the generic VJM model (null-space form of 2.33) agrees as well
        let generic = vjm_against_msa(
            &Generic(&stiffness),
            |x, q| stiffness.msa_structure(x, q),
            &configurations,
            stiffness.robot().model().characteristic_length(),
            1e-9,
        )
        .unwrap();
        assert!(generic.passed(), "{name}, generic VJM: {generic:?}");
    }
}

/// The generic VJM model of a chain, as a stiffness model.
struct Generic<'a>(&'a ChainStiffness<3>);

impl StiffnessModel<3> for Generic<'_> {
    fn cartesian_stiffness(
        &self,
        x: &Vector<3>,
        q: &Vector<3>,
    ) -> pkm_stiffness::Result<nalgebra::Matrix6<f64>> {
        self.0.vjm_model(x, q)?.cartesian_stiffness()
    }
}

/// The shipped description `file` for the VJM and the same with `from` replaced by `to` for
/// the MSA, and the other way round: the check must fail.
fn assert_detected(file: &str, from: &str, to: &str) {
    let text = text(file);
    let broken = text.replace(from, to);
    assert_ne!(text, broken, "{from}");
    let (good, broken) = (model(&text), model(&broken));
    let configurations = sample_configurations(good.robot(), cases(), 0.15, 5);
    let length = good.robot().model().characteristic_length();
    for (vjm, msa) in [(&good, &broken), (&broken, &good)] {
        let report = vjm_against_msa(
            vjm,
            |x, q| msa.msa_structure(x, q),
            &configurations,
            length,
            1e-9,
        )
        .unwrap();
        assert!(!report.passed(), "{file}, {to}: {report:?}");
        assert!(
            report.worst_relative_difference > 1e-4,
            "{file}, {to}: {report:?}"
        );
    }
}

#[test]
fn a_beam_with_the_wrong_section_in_one_path_is_detected() {
    // the 3-PRR's bars 26 mm -> 25 mm
    assert_detected("prr3_stiffness", "r_j = 0.026", "r_j = 0.025");
    // the Orthoglide's small sides: 1 % more mass, a 0.5 % larger radius
    assert_detected("orthoglide_stiffness", "m_side = 0.095", "m_side = 0.096");
}

#[test]
fn a_wrong_spring_in_one_path_is_detected() {
    // the 3-RRR's actuators 2e4 -> 2.2e4 N m/rad
    assert_detected("rrr3_stiffness", "k_a = 2.0e4", "k_a = 2.2e4");
    // the Orthoglide's ball screw 12.5 mm -> 12 mm
    assert_detected("orthoglide_stiffness", "r_bs = 0.0125", "r_bs = 0.012");
}

#[test]
fn a_report_without_configurations_does_not_pass() {
    let stiffness = model(&text("prr3_stiffness"));
    let report = chain_vjm_against_msa(&stiffness, &[], 1e-9).unwrap();
    assert!(!report.passed());
    assert!(chain_vjm_against_msa(&stiffness, &[], 0.0).is_err());
}
