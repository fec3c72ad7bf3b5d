//! Progress bars with ETA on standard error, hidden when standard error is not a terminal
//! (or with `--json`, whose output is for programs).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// A progress bar of `total` steps labelled `message`; hidden unless `visible` and standard
/// error is a terminal.
#[must_use]
pub fn bar(total: usize, message: &str, visible: bool) -> ProgressBar {
    let bar = ProgressBar::with_draw_target(
        Some(total as u64),
        if visible && std::io::stderr().is_terminal() {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    if let Ok(style) = ProgressStyle::with_template(
        "{msg:28} [{elapsed_precise}] {wide_bar} {pos}/{len} ETA {eta}",
    ) {
        bar.set_style(style);
    }
    bar.set_message(message.to_owned());
    bar
}
