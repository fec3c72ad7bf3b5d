//! The settings of `pkm analyze`: an optional TOML file ([`AnalyzeConfig`]) and command-line
//! flags ([`AnalyzeFlags`], which win), checked into [`Options`] with resource bounds. A bad
//! value is an error naming the file and field (or the flag) and the value.

use std::path::Path;

use serde::Deserialize;

use crate::config::{self, Checker, load};
use crate::error::{CliError, Result};

/// Largest grid resolution (points per axis) of the reachable workspace: `41^3` = 68 921
/// poses for a 3-D workspace.
pub const MAX_RESOLUTION: i64 = 41;
/// Largest resolution (cells per axis) of a `1/kappa` section map: `101^2` poses per map.
pub const MAX_SECTION_RESOLUTION: i64 = 101;
/// Most samples of each swept orientation coordinate in the regular workspace.
pub const MAX_ORIENTATION_SAMPLES: i64 = 9;
/// Most poses the regular-workspace search may evaluate (lattice positions of the largest
/// region, `(2 max_radius / step + 1)^d`, times the orientation samples).
pub const MAX_REGULAR_POSES: usize = 2_000_000;

/// The optional settings file of `pkm analyze` (every field optional; see
/// `examples/configs/analyze.toml`).
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnalyzeConfig {
    /// Working mode of the analysis (default: the mode with the best `1/kappa` at home
    /// among those that reach home within the joint limits, the lowest index on a tie).
    pub working_mode: Option<i64>,
    /// The reachable-workspace grid.
    #[serde(default)]
    pub workspace: WorkspaceConfig,
    /// The regular workspace.
    #[serde(default)]
    pub regular: RegularConfig,
    /// The `1/kappa` section maps.
    #[serde(default)]
    pub sections: SectionsConfig,
}

/// `[workspace]`: the grid of the reachable workspace.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceConfig {
    /// Grid points per spanned axis, odd (home is the middle point), `3..=41`; default 21.
    pub resolution: Option<i64>,
    /// Half-width of the grid box around home (m; rad for a pointing mechanism); default
    /// the description's search radius (`operational.search_radius`).
    pub half_width: Option<f64>,
}

/// `[regular]`: the regular workspace.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RegularConfig {
    /// `disc`, `square` (in the first two spanned coordinates), `sphere` or `cube` (3-D
    /// workspaces); default `disc` for a 2-D and `cube` for a 3-D workspace.
    pub shape: Option<ShapeName>,
    /// Lattice step of the search (m; rad for a pointing mechanism), `> 0`; default half
    /// the workspace grid's step.
    pub step: Option<f64>,
    /// Smallest `1/kappa` of the normalized Jacobian allowed in the region, `(0, 1]`;
    /// default 0.1.
    pub min_inverse_condition: Option<f64>,
    /// Half range (deg) of every orientation coordinate swept at each position, `>= 0`;
    /// default 0 (the home orientation only).
    pub orientation_half_range_deg: Option<f64>,
    /// Samples of each swept orientation coordinate, `1..=9`; default 3 (1 when the half
    /// range is 0).
    pub orientation_samples: Option<i64>,
}

/// `[sections]`: the maps of `1/kappa` over planar sections through home.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SectionsConfig {
    /// Cells per axis, `2..=101`; default 41.
    pub resolution: Option<i64>,
}

/// The shape of the regular workspace, by name.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, clap::ValueEnum)]
#[serde(rename_all = "snake_case")]
pub enum ShapeName {
    /// A disc (radius: the disc's).
    Disc,
    /// An axis-aligned square (radius: half its edge).
    Square,
    /// A ball (radius: the ball's).
    Sphere,
    /// An axis-aligned cube (radius: half its edge).
    Cube,
}

impl ShapeName {
    /// Number of coordinates the shape spans.
    pub fn dimension(self) -> usize {
        match self {
            Self::Disc | Self::Square => 2,
            Self::Sphere | Self::Cube => 3,
        }
    }
}

/// The command-line flags of `pkm analyze` that override the settings file.
#[derive(Debug, Default, clap::Args)]
pub struct AnalyzeFlags {
    /// Settings file (TOML; every field optional, see `examples/configs/analyze.toml`).
    #[arg(long)]
    pub config: Option<std::path::PathBuf>,
    /// Working mode (default: the best-conditioned one at home).
    #[arg(long = "mode")]
    pub working_mode: Option<i64>,
    /// Grid points per axis of the reachable workspace (odd, 3..=41).
    #[arg(long, allow_negative_numbers = true)]
    pub resolution: Option<i64>,
    /// Half-width of the workspace grid around home (m; rad for a pointing mechanism).
    #[arg(long, allow_negative_numbers = true)]
    pub half_width: Option<f64>,
    /// Shape of the regular workspace.
    #[arg(long, value_enum)]
    pub shape: Option<ShapeName>,
    /// Lattice step of the regular-workspace search (m; rad for a pointing mechanism).
    #[arg(long, allow_negative_numbers = true)]
    pub regular_step: Option<f64>,
    /// Smallest 1/kappa in the regular workspace, in (0, 1].
    #[arg(long, allow_negative_numbers = true)]
    pub min_inverse_condition: Option<f64>,
    /// Cells per axis of the 1/kappa section maps (2..=101).
    #[arg(long, allow_negative_numbers = true)]
    pub section_resolution: Option<i64>,
}

/// The checked settings of one analysis.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// The working mode, if set.
    pub working_mode: Option<u32>,
    /// Grid points per spanned axis (odd).
    pub resolution: usize,
    /// Half-width of the grid box, if set (m or rad).
    pub half_width: Option<f64>,
    /// The shape, if set.
    pub shape: Option<ShapeName>,
    /// The regular-workspace lattice step, if set (m or rad).
    pub regular_step: Option<f64>,
    /// Smallest `1/kappa` in the regular workspace.
    pub min_inverse_condition: f64,
    /// Half range of the swept orientations (rad).
    pub orientation_half_range: f64,
    /// Samples of each swept orientation coordinate.
    pub orientation_samples: usize,
    /// Cells per axis of the section maps.
    pub section_resolution: usize,
}

/// Where a setting comes from: a field of the settings file or a flag.
#[derive(Clone, Copy)]
enum Origin<'a> {
    File(Checker<'a>),
    Flag,
}

impl Origin<'_> {
    /// The error for `name` = `value`: a file field (`regular.shape`) or a flag
    /// (`--shape`).
    fn error(self, name: &str, value: impl ToString, reason: &str) -> CliError {
        match self {
            Origin::File(c) => c.error(name, value, reason),
            Origin::Flag => CliError::Flag {
                flag: name.to_owned(),
                value: value.to_string(),
                reason: reason.to_owned(),
            },
        }
    }

    /// An integer in `lo..=hi`.
    fn int_in(self, name: &str, value: i64, lo: i64, hi: i64) -> Result<usize> {
        match usize::try_from(value) {
            Ok(v) if (lo..=hi).contains(&value) => Ok(v),
            _ => Err(self.error(name, value, &format!("must be an integer in {lo}..={hi}"))),
        }
    }

    /// An odd integer in `lo..=hi`.
    fn odd_in(self, name: &str, value: i64, lo: i64, hi: i64) -> Result<usize> {
        let v = self.int_in(name, value, lo, hi)?;
        if v % 2 == 1 {
            Ok(v)
        } else {
            Err(self.error(name, value, &format!("must be odd (in {lo}..={hi})")))
        }
    }

    /// A finite number `> 0` ([`config::positive`]).
    fn positive(self, name: &str, value: f64) -> Result<f64> {
        config::positive(value).map_err(|reason| self.error(name, value, reason))
    }

    /// A finite number in `(0, 1]` ([`config::fraction`]).
    fn fraction(self, name: &str, value: f64) -> Result<f64> {
        config::fraction(value).map_err(|reason| self.error(name, value, reason))
    }
}

/// Applies the checked value of `name` to `slot`: a setting present in both the file and the
/// flags takes the flag's value (both are checked).
fn set<T, U>(
    slot: &mut U,
    file: (Origin<'_>, &str, Option<T>),
    flag: (&str, Option<T>),
    check: impl Fn(Origin<'_>, &str, T) -> Result<U>,
) -> Result<()> {
    if let Some(v) = file.2 {
        *slot = check(file.0, file.1, v)?;
    }
    if let Some(v) = flag.1 {
        *slot = check(Origin::Flag, flag.0, v)?;
    }
    Ok(())
}

impl Options {
    /// The settings of `config` (if any) overridden by `flags`, checked.
    ///
    /// # Errors
    /// [`CliError::Field`] (file, field, value) or [`CliError::Flag`] for a bad value, and
    /// the errors of reading the settings file.
    pub fn new(flags: &AnalyzeFlags) -> Result<Self> {
        let config: AnalyzeConfig = match &flags.config {
            Some(file) => load(file)?,
            None => AnalyzeConfig::default(),
        };
        let path = flags.config.as_deref().unwrap_or(Path::new("(no file)"));
        let file = Origin::File(Checker::new(path));
        let mut o = Options {
            working_mode: None,
            resolution: 21,
            half_width: None,
            shape: None,
            regular_step: None,
            min_inverse_condition: 0.1,
            orientation_half_range: 0.0,
            orientation_samples: 0,
            section_resolution: 41,
        };
        let mode_range = |origin: Origin<'_>, name: &str, v: i64| {
            origin
                .int_in(name, v, 0, i64::from(u32::MAX))
                .map(|m| Some(m as u32))
        };
        set(
            &mut o.working_mode,
            (file, "working_mode", config.working_mode),
            ("--mode", flags.working_mode),
            mode_range,
        )?;
        set(
            &mut o.resolution,
            (file, "workspace.resolution", config.workspace.resolution),
            ("--resolution", flags.resolution),
            |origin, name, v| origin.odd_in(name, v, 3, MAX_RESOLUTION),
        )?;
        set(
            &mut o.half_width,
            (file, "workspace.half_width", config.workspace.half_width),
            ("--half-width", flags.half_width),
            |origin, name, v| origin.positive(name, v).map(Some),
        )?;
        set(
            &mut o.shape,
            (file, "regular.shape", config.regular.shape),
            ("--shape", flags.shape),
            |_, _, v| Ok(Some(v)),
        )?;
        set(
            &mut o.regular_step,
            (file, "regular.step", config.regular.step),
            ("--regular-step", flags.regular_step),
            |origin, name, v| origin.positive(name, v).map(Some),
        )?;
        set(
            &mut o.min_inverse_condition,
            (
                file,
                "regular.min_inverse_condition",
                config.regular.min_inverse_condition,
            ),
            ("--min-inverse-condition", flags.min_inverse_condition),
            |origin, name, v| origin.fraction(name, v),
        )?;
        set(
            &mut o.section_resolution,
            (file, "sections.resolution", config.sections.resolution),
            ("--section-resolution", flags.section_resolution),
            |origin, name, v| origin.int_in(name, v, 2, MAX_SECTION_RESOLUTION),
        )?;
        if let Some(deg) = config.regular.orientation_half_range_deg {
            if !(deg.is_finite() && (0.0..=180.0).contains(&deg)) {
                return Err(file.error(
                    "regular.orientation_half_range_deg",
                    deg,
                    "must be in [0, 180]",
                ));
            }
            o.orientation_half_range = deg.to_radians();
        }
        o.orientation_samples = match config.regular.orientation_samples {
            Some(n) => file.int_in("regular.orientation_samples", n, 1, MAX_ORIENTATION_SAMPLES)?,
            None if o.orientation_half_range > 0.0 => 3,
            None => 1,
        };
        Ok(o)
    }

    /// The error of a shape that does not fit a workspace of `dimension` coordinates.
    pub fn shape_error(&self, flags: &AnalyzeFlags, dimension: usize) -> CliError {
        let shape = self
            .shape
            .map_or(String::new(), |s| format!("{s:?}").to_lowercase());
        let reason = format!("a {dimension}-D workspace takes a disc or a square, not a 3-D shape");
        match (&flags.shape, &flags.config) {
            (None, Some(file)) => Checker::new(file).error("regular.shape", shape, &reason),
            _ => Origin::Flag.error("--shape", shape, &reason),
        }
    }

    /// The error of a working mode that the mechanism, with `count` modes, does not have.
    pub fn mode_error(&self, flags: &AnalyzeFlags, count: u32) -> CliError {
        let mode = self.working_mode.unwrap_or_default();
        let reason = format!("the mechanism has the working modes 0..{count}");
        match (&flags.config, flags.working_mode) {
            (Some(file), None) => Checker::new(file).error("working_mode", mode, &reason),
            _ => Origin::Flag.error("--mode", mode, &reason),
        }
    }

    /// The error of a regular-workspace search larger than [`MAX_REGULAR_POSES`].
    pub fn budget_error(&self, flags: &AnalyzeFlags, poses: usize) -> CliError {
        let reason = format!(
            "the regular-workspace search would evaluate up to {poses} poses, more than \
             {MAX_REGULAR_POSES}: raise regular.step or lower regular.orientation_samples"
        );
        let step = self
            .regular_step
            .map_or("(default)".to_owned(), |s| s.to_string());
        match (&flags.config, flags.regular_step) {
            (Some(file), None) => Checker::new(file).error("regular.step", step, &reason),
            _ => Origin::Flag.error("--regular-step", step, &reason),
        }
    }
}
