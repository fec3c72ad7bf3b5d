#![doc = include_str!("../README.md")]
#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(
    not(test),
    warn(clippy::unwrap_used, clippy::expect_used, clippy::panic)
)]

pub mod harness;
pub mod strategies;

pub use harness::{check, check_value, check_within, non_finite_token};

/// Everyday number of cases of each fuzz test, small enough for the workspace's
/// `cargo test` (the CI step and the long run set [`CASES_VARIABLE`]).
pub const DEFAULT_CASES: u32 = 24;

/// The environment variable that sets the number of cases of every fuzz test.
pub const CASES_VARIABLE: &str = "PKM_FUZZ_CASES";

/// The number of cases of each fuzz test: [`CASES_VARIABLE`] when it is set to a number,
/// otherwise the workspace's property-test count
/// ([`pkm_kinematics::validation::property_cases`], `PROPTEST_CASES` or
/// [`DEFAULT_CASES`]), so that `scripts/proptest-fresh` lengthens this suite as it does
/// every other property test.
///
/// ```
/// if std::env::var_os(pkm_fuzz::CASES_VARIABLE).is_none()
///     && std::env::var_os("PROPTEST_CASES").is_none()
/// {
///     assert_eq!(pkm_fuzz::cases(), pkm_fuzz::DEFAULT_CASES);
/// }
/// ```
#[must_use]
pub fn cases() -> u32 {
    std::env::var(CASES_VARIABLE)
        .ok()
        .and_then(|cases| cases.trim().parse().ok())
        .unwrap_or_else(|| pkm_kinematics::validation::property_cases(DEFAULT_CASES))
}

/// The proptest configuration of every fuzz test: [`cases`] cases from the workspace's fixed
/// seed (`PROPTEST_RNG_SEED` in `.cargo/config.toml`), and up to four rejected cases per case.
#[must_use]
pub fn config() -> proptest::test_runner::Config {
    let cases = cases();
    proptest::test_runner::Config {
        // the tests that keep out values a constructor does not check yet reject many cases
        max_global_rejects: cases.saturating_mul(4).max(1024),
        ..proptest::test_runner::Config::with_cases(cases)
    }
}
