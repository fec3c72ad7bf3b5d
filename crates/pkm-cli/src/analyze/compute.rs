//! The computations of `pkm analyze` for a mechanism of `N` operational coordinates: the
//! reachable workspace on a grid, the regular workspace, `1/kappa` and singularity distances
//! over planar sections, joint ranges and the assembly modes at home.

use rayon::prelude::*;

use pkm::kinematics::chain::{ChainMechanism, OperationalSpace};
use pkm::kinematics::workspace::{box_samples, range_samples};
use pkm::kinematics::{
    CoordinateKind, KinematicsError, Mechanism, OrientationRange, RegularShape, RegularWorkspace,
    RegularWorkspaceSearch, SingularityDistance, Vector, WorkingMode, inverse_condition_number,
    regular_workspace, singularity_distance,
};

use super::options::{MAX_REGULAR_POSES, Options, ShapeName};

/// What makes a requested analysis impossible, to be reported with the file or the setting.
#[derive(Debug)]
pub enum Refusal {
    /// A 3-D shape for a 2-D workspace.
    Shape(usize),
    /// A regular-workspace search above [`MAX_REGULAR_POSES`] poses.
    Budget(usize),
    /// The working mode set is not one of the mechanism's (it has this many).
    Mode(u32),
    /// Home is not reachable in any working mode within the joint limits.
    HomeUnreachable,
    /// A kinematic error.
    Kinematics(KinematicsError),
}

impl From<KinematicsError> for Refusal {
    fn from(e: KinematicsError) -> Self {
        Self::Kinematics(e)
    }
}

/// Below this singularity distance (inverse condition number of the dimensionless `A` or
/// `B`, see [`singularity_distance`]) a pose counts as near a singularity.
pub const NEAR_SINGULAR: f64 = 0.05;

/// Names of the operational coordinates of each space (`x, y, phi`; `x, y, z`; `pan, tilt`;
/// `x, y, z, roll, pitch, yaw`).
pub fn coordinate_names(space: OperationalSpace) -> &'static [&'static str] {
    match space {
        OperationalSpace::Planar => &["x", "y", "phi"],
        OperationalSpace::Translational => &["x", "y", "z"],
        OperationalSpace::Pointing => &["pan", "tilt"],
        OperationalSpace::Pose => &["x", "y", "z", "roll", "pitch", "yaw"],
    }
}

/// Two values of `1/kappa` closer than this are a tie in the choice of the working mode.
const TIE: f64 = 1e-9;

/// One reachable pose: the actuated joints and the kinetostatic indices there.
#[derive(Clone, Copy, Debug)]
pub struct Point<const N: usize> {
    /// The pose.
    pub x: Vector<N>,
    /// The actuated joints (m or rad), within their limits.
    pub q: Vector<N>,
    /// `1/kappa` of the normalized Jacobian (0 on a serial singularity).
    pub inverse_condition: f64,
    /// Distances to the parallel and serial singularities.
    pub singularity: SingularityDistance,
}

/// The pose `x` in working mode `mode`, if it is reachable within the joint limits.
fn evaluate<const N: usize>(
    m: &ChainMechanism<N>,
    x: &Vector<N>,
    mode: WorkingMode,
) -> Option<Point<N>> {
    let q = m.inverse_kinematics_within_limits(x, mode).ok()?;
    let singularity = singularity_distance(m, x, &q).ok()?;
    let inverse_condition = match m.normalized_jacobian(x, &q) {
        Ok(j) => inverse_condition_number(&j),
        Err(KinematicsError::Singular { .. }) => 0.0,
        Err(_) => return None,
    };
    Some(Point {
        x: *x,
        q,
        inverse_condition,
        singularity,
    })
}

/// A planar section through home: a grid over two coordinates, the others at home.
#[derive(Clone, Debug)]
pub struct Section<const N: usize> {
    /// The two coordinates (indices) spanning the section.
    pub axes: [usize; 2],
    /// Cell centres along `axes[0]`.
    pub xs: Vec<f64>,
    /// Cell centres along `axes[1]`.
    pub ys: Vec<f64>,
    /// `cells[j][i]` at `(xs[i], ys[j])`, `None` where unreachable.
    pub cells: Vec<Vec<Option<Point<N>>>>,
}

/// Range of one leg coordinate over the reachable grid.
#[derive(Clone, Debug)]
pub struct CoordinateRange {
    /// Leg index.
    pub leg: usize,
    /// Coordinate index in the leg.
    pub coordinate: usize,
    /// The described joint it belongs to.
    pub joint: usize,
    /// Whether it is the leg's actuated coordinate.
    pub actuated: bool,
    /// Whether it is an angle (rad) rather than a length (m).
    pub angular: bool,
    /// Smallest and largest value; for angles, as solved in `(-pi, pi]`.
    pub min: f64,
    /// See `min`.
    pub max: f64,
    /// The joint limits of an actuated coordinate (none when it has none).
    pub limits: Option<(f64, f64)>,
}

/// One assembly mode at the joint positions of home.
#[derive(Clone, Copy, Debug)]
pub struct AssemblyMode<const N: usize> {
    /// The pose.
    pub x: Vector<N>,
    /// Distance to home (norm of the coordinate difference, angles wrapped).
    pub distance_to_home: f64,
    /// `1/kappa` of the normalized Jacobian there (0 on a serial singularity).
    pub inverse_condition: f64,
    /// Distances to the singularities there.
    pub singularity: Option<SingularityDistance>,
}

/// Everything `pkm analyze` computes.
#[derive(Clone, Debug)]
pub struct Analysis<const N: usize> {
    /// The working mode analysed.
    pub mode: WorkingMode,
    /// Whether the mode was chosen (best `1/kappa` at home) rather than set.
    pub mode_chosen: bool,
    /// Home, evaluated.
    pub home: Point<N>,
    /// The coordinates spanning the workspace grid (the linear ones; the angular ones of a
    /// pointing mechanism).
    pub spanned: Vec<usize>,
    /// Half-width of the grid box (m or rad).
    pub half_width: f64,
    /// Grid points per spanned axis.
    pub resolution: usize,
    /// Step of the grid (m or rad).
    pub grid_step: f64,
    /// The reachable grid poses.
    pub reachable: Vec<Point<N>>,
    /// Number of grid poses.
    pub grid_poses: usize,
    /// The regular-workspace search and its result.
    pub regular: (RegularWorkspaceSearch<N>, RegularWorkspace<N>),
    /// The shape of the regular workspace.
    pub shape: ShapeName,
    /// Smallest `1/kappa` allowed in the regular workspace.
    pub min_inverse_condition: f64,
    /// The section maps.
    pub sections: Vec<Section<N>>,
    /// Ranges of every leg coordinate over the reachable grid.
    pub ranges: Vec<CoordinateRange>,
    /// The assembly modes at home's joint positions.
    pub assembly_modes: Vec<AssemblyMode<N>>,
}

/// The working mode: the one set, or the one with the best `1/kappa` at home among those
/// that reach home within the limits (the lowest index on a tie, within [`TIE`]: modes that
/// are equally conditioned, as the wrist's four at its isotropic home, differ by rounding).
fn working_mode<const N: usize>(
    m: &ChainMechanism<N>,
    home: &Vector<N>,
    set: Option<u32>,
) -> Result<(WorkingMode, bool, Point<N>), Refusal> {
    if let Some(mode) = set {
        let mode = WorkingMode(mode);
        if mode.0 >= m.working_mode_count() {
            return Err(Refusal::Mode(m.working_mode_count()));
        }
        // the kinematic error says why home is not reachable in this mode
        m.inverse_kinematics_within_limits(home, mode)?;
        let point = evaluate(m, home, mode).ok_or(Refusal::HomeUnreachable)?;
        return Ok((mode, false, point));
    }
    (0..m.working_mode_count())
        .filter_map(|k| evaluate(m, home, WorkingMode(k)).map(|p| (WorkingMode(k), p)))
        .fold(
            None,
            |best: Option<(WorkingMode, Point<N>)>, (k, p)| match best {
                Some((_, b)) if b.inverse_condition >= p.inverse_condition - TIE => best,
                _ => Some((k, p)),
            },
        )
        .map(|(k, p)| (k, true, p))
        .ok_or(Refusal::HomeUnreachable)
}

/// The regular shape on the spanned coordinates.
fn regular_shape(spanned: &[usize], shape: ShapeName) -> Result<RegularShape, Refusal> {
    let two = || [spanned[0], spanned[1]];
    Ok(match (shape, spanned.len()) {
        (ShapeName::Disc, _) => RegularShape::Disc { axes: two() },
        (ShapeName::Square, _) => RegularShape::Square { axes: two() },
        (ShapeName::Sphere, 3) => RegularShape::Sphere {
            axes: [spanned[0], spanned[1], spanned[2]],
        },
        (ShapeName::Cube, 3) => RegularShape::Cube {
            axes: [spanned[0], spanned[1], spanned[2]],
        },
        (_, d) => return Err(Refusal::Shape(d)),
    })
}

/// Runs the analysis of `m` with the checked `options`.
///
/// # Errors
/// A [`Refusal`] when the options do not fit the mechanism, home is unreachable, or a
/// kinematic computation fails.
pub fn analyze<const N: usize>(
    m: &ChainMechanism<N>,
    options: &Options,
) -> Result<Analysis<N>, Refusal> {
    let model = m.model();
    let home = Vector::<N>::from_fn(|j, _| model.home()[j]);
    let (mode, mode_chosen, home_point) = working_mode(m, &home, options.working_mode)?;
    let kinds = m.operational_kinds();
    let mut spanned: Vec<usize> = (0..N)
        .filter(|&j| kinds[j] == CoordinateKind::Linear)
        .collect();
    if spanned.is_empty() {
        spanned = (0..N).collect();
    }
    let half_width = options.half_width.unwrap_or(model.search_radius());
    let default_shape = if spanned.len() == 3 {
        ShapeName::Cube
    } else {
        ShapeName::Disc
    };
    let shape = options.shape.unwrap_or(default_shape);
    let res = options.resolution;
    // the reachable grid
    let (lo, hi) = (
        Vector::<N>::from_fn(|j, _| {
            home[j]
                - if spanned.contains(&j) {
                    half_width
                } else {
                    0.0
                }
        }),
        Vector::<N>::from_fn(|j, _| {
            home[j]
                + if spanned.contains(&j) {
                    half_width
                } else {
                    0.0
                }
        }),
    );
    let counts: [usize; N] = std::array::from_fn(|j| if spanned.contains(&j) { res } else { 1 });
    let grid = box_samples(&lo, &hi, counts);
    let grid_poses = grid.len();
    let reachable: Vec<Point<N>> = grid
        .par_iter()
        .filter_map(|x| evaluate(m, x, mode))
        .collect();
    // the regular workspace, on the grid's lattice
    let orientations: Vec<OrientationRange> = (0..N)
        .filter(|j| !spanned.contains(j))
        .filter(|&j| kinds[j] == CoordinateKind::Angular && options.orientation_samples > 1)
        .map(|axis| OrientationRange {
            axis,
            half_range: options.orientation_half_range,
            samples: options.orientation_samples,
        })
        .collect();
    let regular_shape = regular_shape(&spanned, shape)?;
    let grid_step = 2.0 * half_width / (res - 1) as f64;
    let step = options.regular_step.unwrap_or(0.5 * grid_step);
    let shells = (half_width / step).floor();
    let positions = (2.0 * shells + 1.0).powi(shape.dimension() as i32);
    let poses = positions * (options.orientation_samples as f64).powi(orientations.len() as i32);
    if poses > MAX_REGULAR_POSES as f64 {
        return Err(Refusal::Budget(poses.min(usize::MAX as f64) as usize));
    }
    let search = RegularWorkspaceSearch {
        centre: home,
        shape: regular_shape,
        orientations,
        step,
        max_radius: half_width,
    };
    let min_ci = options.min_inverse_condition;
    let regular = regular_workspace(&search, |x| {
        evaluate(m, x, mode).is_some_and(|p| p.inverse_condition >= min_ci)
    })?;
    // the sections cover the reachable grid poses and one grid step around them
    let bounds = |j: usize| -> (f64, f64) {
        let (lo, hi) = reachable
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                (l.min(p.x[j]), h.max(p.x[j]))
            });
        if lo <= hi {
            (
                (lo - grid_step).max(home[j] - half_width),
                (hi + grid_step).min(home[j] + half_width),
            )
        } else {
            (home[j] - half_width, home[j] + half_width)
        }
    };
    let sections = section_axes(&spanned)
        .into_iter()
        .map(|axes| {
            let extent = [bounds(axes[0]), bounds(axes[1])];
            section(m, mode, &home, axes, extent, options.section_resolution)
        })
        .collect();
    Ok(Analysis {
        mode,
        mode_chosen,
        ranges: coordinate_ranges(m, &reachable),
        assembly_modes: assembly_modes(m, &home_point)?,
        home: home_point,
        spanned,
        half_width,
        resolution: res,
        grid_step,
        reachable,
        grid_poses,
        regular: (search, regular),
        shape,
        min_inverse_condition: min_ci,
        sections,
    })
}

/// The coordinate pairs of the sections: every pair of the spanned coordinates.
fn section_axes(spanned: &[usize]) -> Vec<[usize; 2]> {
    let mut out = Vec::new();
    for (k, &a) in spanned.iter().enumerate() {
        for &b in &spanned[k + 1..] {
            out.push([a, b]);
        }
    }
    out
}

/// The section through home over `axes`, `cells` per axis on the ranges `extent` (cell
/// centres, end points included).
fn section<const N: usize>(
    m: &ChainMechanism<N>,
    mode: WorkingMode,
    home: &Vector<N>,
    axes: [usize; 2],
    extent: [(f64, f64); 2],
    cells: usize,
) -> Section<N> {
    let centres = |(lo, hi): (f64, f64)| range_samples(lo, hi, cells);
    let (xs, ys) = (centres(extent[0]), centres(extent[1]));
    let cells = ys
        .par_iter()
        .map(|&y| {
            xs.iter()
                .map(|&x| {
                    let mut pose = *home;
                    pose[axes[0]] = x;
                    pose[axes[1]] = y;
                    evaluate(m, &pose, mode)
                })
                .collect()
        })
        .collect();
    Section {
        axes,
        xs,
        ys,
        cells,
    }
}

/// The range of every leg coordinate over the reachable poses.
fn coordinate_ranges<const N: usize>(
    m: &ChainMechanism<N>,
    reachable: &[Point<N>],
) -> Vec<CoordinateRange> {
    let legs = m.model().legs();
    let limits = m.joint_limits();
    let solved: Vec<_> = reachable
        .par_iter()
        .filter_map(|p| m.leg_coordinates(&p.x, &p.q).ok())
        .collect();
    let mut out = Vec::new();
    for (i, leg) in legs.iter().enumerate() {
        for k in 0..leg.coordinate_count() {
            let values = solved.iter().map(|c| c[i][k]);
            let (min, max) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
            let actuated = k == leg.actuated_coordinate();
            out.push(CoordinateRange {
                leg: i,
                coordinate: k,
                joint: leg.joint_of(k),
                actuated,
                angular: leg.is_angular(k),
                min,
                max,
                limits: actuated
                    .then(|| (limits.min[i], limits.max[i]))
                    .filter(|(lo, hi)| lo.is_finite() || hi.is_finite()),
            });
        }
    }
    out
}

/// The assembly modes that forward kinematics finds at the joint positions of home.
fn assembly_modes<const N: usize>(
    m: &ChainMechanism<N>,
    home: &Point<N>,
) -> Result<Vec<AssemblyMode<N>>, Refusal> {
    let angular = m.operational_kinds().map(|k| k == CoordinateKind::Angular);
    let poses = m.forward_kinematics(&home.q)?;
    Ok(poses
        .into_iter()
        .map(|x| {
            let d = Vector::<N>::from_fn(|j, _| {
                let d = x[j] - home.x[j];
                if angular[j] {
                    (d + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU)
                        - std::f64::consts::PI
                } else {
                    d
                }
            });
            let inverse_condition = m
                .normalized_jacobian(&x, &home.q)
                .map_or(0.0, |j| inverse_condition_number(&j));
            AssemblyMode {
                x,
                distance_to_home: d.norm(),
                inverse_condition,
                singularity: singularity_distance(m, &x, &home.q).ok(),
            }
        })
        .collect())
}
