//! The time-boxed call every fuzz test makes, and its finite-or-error check.
//!
//! [`check`] runs one call of a public entry point on a worker thread and waits at most
//! [`DEADLINE`] for it. The test case fails, naming the entry point and the input, when the
//! call
//! * panics (the panic message is reported),
//! * does not return within the deadline (a hang, or work far beyond any budget),
//! * returns `Ok` holding a non-finite float: the `Debug` form of the value is searched for
//!   `NaN` and `inf` outside string literals ([`non_finite_token`]), which covers every
//!   float of every field, vector and matrix without a trait implemented for each type,
//! * or returns an error whose message (`Display`) panics.
//!
//! A test chooses what it checks by what its closure returns: a constructor whose value
//! holds legitimately infinite fields (unbounded joint limits) returns the quantities a
//! caller reads (parameters, results) instead of the whole value.

use std::fmt::{Debug, Display};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::sync::mpsc;
use std::thread;
use std::time::Duration;

use proptest::test_runner::TestCaseError;

/// The longest a single call may take before it counts as a hang. Every entry point the
/// suite calls answers in well under a second on valid input; the margin is for a machine
/// shared with other builds.
pub const DEADLINE: Duration = Duration::from_secs(60);

/// The longest excerpt of a value's `Debug` form quoted in a failure message (characters).
const EXCERPT: usize = 600;

/// What the worker thread sends back: `Ok(Some(debug))` for an `Ok` value, `Ok(None)` for an
/// error (its message formatted), `Err(message)` for a panic.
type Outcome = Result<Option<String>, String>;

/// Calls `call` on a worker thread within [`DEADLINE`] and checks its outcome (see the
/// module documentation): no panic, no hang, every float of an `Ok` value finite.
/// `entry` names the entry point and `input` is what it was given, for the failure message.
///
/// # Errors
/// A [`TestCaseError`] (failure) naming `entry`, `input` and what went wrong.
pub fn check<T, E, F>(entry: &str, input: &dyn Debug, call: F) -> Result<(), TestCaseError>
where
    T: Debug,
    E: Display,
    F: FnOnce() -> Result<T, E> + Send + 'static,
{
    check_within(DEADLINE, entry, input, call)
}

/// As [`check`] with another deadline than [`DEADLINE`].
///
/// # Errors
/// As [`check`].
pub fn check_within<T, E, F>(
    deadline: Duration,
    entry: &str,
    input: &dyn Debug,
    call: F,
) -> Result<(), TestCaseError>
where
    T: Debug,
    E: Display,
    F: FnOnce() -> Result<T, E> + Send + 'static,
{
    let (sender, receiver) = mpsc::channel::<Outcome>();
    let spawned = thread::Builder::new()
        .name(format!("fuzz {entry}"))
        .spawn(move || {
            let outcome = catch_unwind(AssertUnwindSafe(move || match call() {
                Ok(value) => Some(format!("{value:?}")),
                Err(e) => {
                    let _message = e.to_string();
                    None
                }
            }))
            .map_err(|payload| panic_message(payload.as_ref()));
            // the receiver is gone only after a timeout, which has already failed the case
            let _ = sender.send(outcome);
        });
    if let Err(e) = spawned {
        return Err(TestCaseError::fail(format!(
            "{entry}: cannot start a worker thread: {e}"
        )));
    }
    match receiver.recv_timeout(deadline) {
        Ok(Ok(None)) => Ok(()),
        Ok(Ok(Some(debug))) => match non_finite_token(&debug) {
            None => Ok(()),
            Some(at) => Err(TestCaseError::fail(format!(
                "{entry}({input:?}) returned Ok with a non-finite number: ...{}...",
                excerpt(&debug, at)
            ))),
        },
        Ok(Err(message)) => Err(TestCaseError::fail(format!(
            "{entry}({input:?}) panicked: {message}"
        ))),
        Err(_) => Err(TestCaseError::fail(format!(
            "{entry}({input:?}) did not return within {deadline:?}"
        ))),
    }
}

/// As [`check`] for an entry point that cannot fail (it returns a value, not a `Result`).
///
/// # Errors
/// As [`check`].
pub fn check_value<T, F>(entry: &str, input: &dyn Debug, call: F) -> Result<(), TestCaseError>
where
    T: Debug,
    F: FnOnce() -> T + Send + 'static,
{
    check(entry, input, move || {
        Ok::<T, std::convert::Infallible>(call())
    })
}

/// The byte offset of the first `NaN`, `inf` or `-inf` in the `Debug` form `debug` of a
/// value, outside string literals; `None` when every number in it is finite.
///
/// ```
/// use pkm_fuzz::non_finite_token;
/// assert_eq!(non_finite_token("Some([1.0, -2e308])"), None);
/// assert_eq!(non_finite_token("[1.0, -inf]"), Some(7));
/// assert_eq!(non_finite_token("P { x: NaN }"), Some(7));
/// // words that merely contain the letters, and strings, are not numbers
/// assert_eq!(non_finite_token(r#"Info { infeasible: true, why: "f = inf" }"#), None);
/// ```
#[must_use]
pub fn non_finite_token(debug: &str) -> Option<usize> {
    let bytes = debug.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        if c == b'"' {
            // skip the string literal, with its escapes
            i += 1;
            while i < bytes.len() && bytes[i] != b'"' {
                i += if bytes[i] == b'\\' { 2 } else { 1 };
            }
            i += 1;
        } else if c.is_ascii_alphanumeric() || c == b'_' || c == b'.' {
            let start = i;
            while i < bytes.len()
                && (bytes[i].is_ascii_alphanumeric() || bytes[i] == b'_' || bytes[i] == b'.')
            {
                i += 1;
            }
            if matches!(&debug[start..i], "NaN" | "inf") {
                return Some(start);
            }
        } else {
            i += 1;
        }
    }
    None
}

/// As [`non_finite_token`] for a text format whose numbers are quoted (the attributes of an
/// SVG document): quotes do not delimit strings there.
///
/// ```
/// use pkm_fuzz::harness::non_finite_in_text;
/// assert_eq!(non_finite_in_text(r#"<line x1="NaN" y1="2.5"/>"#), Some(10));
/// assert_eq!(non_finite_in_text(r#"<rect class="cell infeasible" x="1"/>"#), None);
/// ```
#[must_use]
pub fn non_finite_in_text(text: &str) -> Option<usize> {
    non_finite_token(&text.replace('"', " "))
}

/// Up to [`EXCERPT`] characters of `text` around byte offset `at`.
fn excerpt(text: &str, at: usize) -> &str {
    let mut start = at.saturating_sub(EXCERPT / 2);
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let mut end = (at + EXCERPT / 2).min(text.len());
    while !text.is_char_boundary(end) {
        end += 1;
    }
    &text[start..end]
}

/// The message of a panic payload (`&str` or `String`, as `panic!` makes them).
fn panic_message(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(a panic without a message)".to_owned()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Each outcome the harness is meant to catch is caught, and a finite or failed call
    /// passes.
    #[test]
    fn the_harness_fails_what_it_should() {
        let input = (1.0, 2.0);
        assert!(check("finite", &input, || Ok::<_, String>(vec![1.0, 1e308])).is_ok());
        assert!(check("error", &input, || Err::<f64, _>("refused".to_owned())).is_ok());
        let nan = check("nan", &input, || Ok::<_, String>([0.0, f64::NAN])).unwrap_err();
        assert!(
            nan.to_string().contains("nan((1.0, 2.0)) returned Ok"),
            "{nan}"
        );
        assert!(check_value("inf", &input, || -f64::INFINITY).is_err());
        let panic = check_value("panic", &input, || -> f64 { panic!("boom") }).unwrap_err();
        assert!(panic.to_string().contains("boom"), "{panic}");
        let slow = || {
            thread::sleep(Duration::from_secs(2));
            Ok::<_, String>(0.0)
        };
        let hang = check_within(Duration::from_millis(50), "hang", &input, slow).unwrap_err();
        assert!(
            hang.to_string().contains("did not return within 50ms"),
            "{hang}"
        );
    }
}
