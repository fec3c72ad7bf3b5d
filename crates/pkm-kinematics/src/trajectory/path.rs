//! Geometric paths parameterized by arc length: lines, circular arcs and their chains.

use crate::ParameterError;
use crate::deserialize_through;
use nalgebra::Vector3;

use crate::error::{KinematicsError, Result, ensure_finite, ensure_positive};
use crate::parameter::{ensure_angle, ensure_length};

/// Relative tolerance (on the path's size) within which consecutive segments must meet.
const JOIN_TOLERANCE: f64 = 1e-9;

/// Position and differential geometry of a path at one arc length `s`.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct PathPoint {
    /// Arc length from the start of the path (m).
    pub s: f64,
    /// Position `p(s)` (m).
    pub position: Vector3<f64>,
    /// Unit tangent `dp/ds`.
    pub tangent: Vector3<f64>,
    /// Curvature vector `d^2p/ds^2` (1/m): zero on a line, `-(p - centre)/R^2` on an arc.
    pub curvature: Vector3<f64>,
}

impl PathPoint {
    /// Unit principal normal (the direction of the curvature vector), `None` on a straight
    /// piece where it is undefined.
    #[must_use]
    pub fn normal(&self) -> Option<Vector3<f64>> {
        self.curvature.try_normalize(1e-12)
    }
}

/// A circular arc `p(theta) = c + R (cos(theta) u + sin(theta) w)` for `theta` from
/// `start_angle` to `start_angle + sweep` (the arc runs from `u` towards `w`).
///
/// With `serde`, an arc deserializes through [`CircularArc::new`], so a hand-edited file
/// with a zero radius or parallel axes is an error, not an arc.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(try_from = "ArcFields")
)]
pub struct CircularArc {
    centre: Vector3<f64>,
    radius: f64,
    u: Vector3<f64>,
    w: Vector3<f64>,
    start_angle: f64,
    sweep: f64,
}

impl CircularArc {
    /// An arc of centre `centre` and radius `radius` (m) in the plane spanned by `u` and `w`,
    /// from angle `start_angle` (rad, measured from `u` towards `w`) over `sweep > 0` rad.
    ///
    /// `u` is normalized and `w` is made orthogonal to it (Gram-Schmidt), so any two
    /// independent vectors of the plane will do; the arc turns from `u` towards `w`.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] on non-finite input, [`KinematicsError::Parameter`]
    /// for a radius outside [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M), a
    /// non-positive sweep, angles outside
    /// [`ANGLE_DOMAIN_RAD`](crate::parameter::ANGLE_DOMAIN_RAD), or when `u` and `w` do not
    /// span a plane.
    pub fn new(
        centre: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
        start_angle: f64,
        sweep: f64,
    ) -> Result<Self> {
        ensure_finite("arc centre", centre.as_slice())?;
        ensure_finite("arc axis u", u.as_slice())?;
        ensure_finite("arc axis w", w.as_slice())?;
        ensure_angle("arc start angle", start_angle)?;
        let radius = ensure_length("R", radius)?;
        let sweep = ensure_angle("arc sweep", ensure_positive("arc sweep", sweep)?)?;
        let degenerate = |name| {
            KinematicsError::Parameter(ParameterError {
                name,
                value: 0.0,
                reason: "the arc axes u and w must be non-zero and not parallel",
            })
        };
        // axes so long that their norm overflows (1e308) are scaled down first
        let within_range = |v: Vector3<f64>| {
            if v.norm().is_finite() {
                v
            } else {
                v / v.amax()
            }
        };
        let (u, w) = (within_range(u), within_range(w));
        let u = u.try_normalize(1e-12).ok_or_else(|| degenerate("u"))?;
        let w = (w - u * u.dot(&w))
            .try_normalize(1e-12)
            .ok_or_else(|| degenerate("w"))?;
        Ok(Self {
            centre,
            radius,
            u,
            w,
            start_angle,
            sweep,
        })
    }

    /// Centre (m).
    #[must_use]
    pub fn centre(&self) -> Vector3<f64> {
        self.centre
    }

    /// Radius (m).
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// Unit normal of the arc's plane, `u x w` (the arc turns positively about it).
    #[must_use]
    pub fn plane_normal(&self) -> Vector3<f64> {
        self.u.cross(&self.w)
    }

    /// Arc length `R sweep` (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        self.radius * self.sweep
    }

    fn point(&self, s: f64) -> PathPoint {
        let theta = self.start_angle + s / self.radius;
        let (sin, cos) = theta.sin_cos();
        let radial = self.u * cos + self.w * sin;
        PathPoint {
            s,
            position: self.centre + radial * self.radius,
            tangent: self.w * cos - self.u * sin,
            curvature: -radial / self.radius,
        }
    }
}

deserialize_through!(
    CircularArc,
    ArcFields {
        centre: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
        start_angle: f64,
        sweep: f64,
    },
    |f| CircularArc::new(f.centre, f.radius, f.u, f.w, f.start_angle, f.sweep)
);

/// One smooth piece of a [`Path`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum Segment {
    /// Straight line from `start` to `end` (m).
    Line {
        /// First point (m).
        start: Vector3<f64>,
        /// Last point (m).
        end: Vector3<f64>,
    },
    /// Circular arc.
    Arc(CircularArc),
}

impl Segment {
    /// Length of the segment (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        match self {
            Self::Line { start, end } => (end - start).norm(),
            Self::Arc(arc) => arc.length(),
        }
    }

    /// Point at arc length `s` from the segment's start, `0 <= s <= length` (not checked).
    fn point(&self, s: f64) -> PathPoint {
        match self {
            Self::Line { start, end } => {
                let tangent = (end - start) / self.length();
                PathPoint {
                    s,
                    position: start + tangent * s,
                    tangent,
                    curvature: Vector3::zeros(),
                }
            }
            Self::Arc(arc) => arc.point(s),
        }
    }
}

/// A continuous path made of [`Segment`]s, parameterized by arc length `s` in
/// `[0, length]` (m).
///
/// Built by the constructors below (line, arc, semicircle, circle, polyline, rectangle) or from
/// any chain of segments with [`Path::new`]. The tangent may jump at a junction between two
/// segments (a corner); [`Trajectory::stop_at_corners`](super::Trajectory::stop_at_corners)
/// plans a motion that comes to rest there.
///
/// With `serde`, a path is stored as its `segments` and deserializes through [`Path::new`]
/// (an empty or broken chain is an error).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(into = "PathFields", try_from = "PathFields")
)]
pub struct Path {
    segments: Vec<Segment>,
    /// `ends[k]` is the arc length at the end of segment `k`.
    ends: Vec<f64>,
}

/// The serialized form of a [`Path`], checked by [`Path::new`].
#[cfg(feature = "serde")]
#[derive(serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct PathFields {
    segments: Vec<Segment>,
}

#[cfg(feature = "serde")]
impl TryFrom<PathFields> for Path {
    type Error = KinematicsError;
    fn try_from(f: PathFields) -> Result<Self> {
        Self::new(f.segments)
    }
}

#[cfg(feature = "serde")]
impl From<Path> for PathFields {
    fn from(path: Path) -> Self {
        Self {
            segments: path.segments,
        }
    }
}

impl Path {
    /// A path through `segments`, in order.
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for an empty list, [`KinematicsError::NonFinite`]
    /// for a non-finite point, [`KinematicsError::DegeneratePath`] for a segment of zero
    /// length, [`KinematicsError::DiscontinuousPath`] when a segment does not start where the
    /// previous one ends (tolerance 1e-9 of the path's size).
    pub fn new(segments: Vec<Segment>) -> Result<Self> {
        if segments.is_empty() {
            return Err(KinematicsError::Parameter(ParameterError {
                name: "segments",
                value: 0.0,
                reason: "a path needs at least one segment",
            }));
        }
        let mut ends = Vec::with_capacity(segments.len());
        let mut total = 0.0;
        for (segment, seg) in segments.iter().enumerate() {
            if let Segment::Line { start, end } = seg {
                ensure_finite("line start", start.as_slice())?;
                ensure_finite("line end", end.as_slice())?;
            }
            let length = seg.length();
            if !(length.is_finite() && length > 0.0) {
                return Err(KinematicsError::DegeneratePath { segment, length });
            }
            total += length;
            ends.push(total);
        }
        let path = Self { segments, ends };
        let scale = path.size();
        for k in 1..path.segments.len() {
            let gap = (path.segments[k].point(0.0).position
                - path.segments[k - 1]
                    .point(path.segments[k - 1].length())
                    .position)
                .norm();
            if gap > JOIN_TOLERANCE * scale {
                return Err(KinematicsError::DiscontinuousPath { segment: k, gap });
            }
        }
        Ok(path)
    }

    /// A straight line from `start` to `end` (m).
    ///
    /// # Errors
    /// [`KinematicsError::DegeneratePath`] when `start == end`; see [`Path::new`].
    pub fn line(start: Vector3<f64>, end: Vector3<f64>) -> Result<Self> {
        Self::new(vec![Segment::Line { start, end }])
    }

    /// A circular arc (see [`CircularArc::new`]).
    ///
    /// # Errors
    /// Those of [`CircularArc::new`].
    pub fn arc(
        centre: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
        start_angle: f64,
        sweep: f64,
    ) -> Result<Self> {
        let arc = CircularArc::new(centre, radius, u, w, start_angle, sweep)?;
        Self::new(vec![Segment::Arc(arc)])
    }

    /// A semicircle from `centre + R u` through `centre + R w` to `centre - R u`.
    ///
    /// Traj-I of eq. (3.1) (with erratum 2) is
    /// `semicircle(dr, R, (cos phi, sin phi, 0), (0, 0, 1))`.
    ///
    /// # Errors
    /// Those of [`CircularArc::new`].
    pub fn semicircle(
        centre: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
    ) -> Result<Self> {
        Self::arc(centre, radius, u, w, 0.0, std::f64::consts::PI)
    }

    /// A full circle starting and ending at `centre + R u`, passing through `centre + R w`
    /// after a quarter turn. Traj-II of eq. (3.4) is `circle(dr, R, x, y)`.
    ///
    /// # Errors
    /// Those of [`CircularArc::new`].
    pub fn circle(
        centre: Vector3<f64>,
        radius: f64,
        u: Vector3<f64>,
        w: Vector3<f64>,
    ) -> Result<Self> {
        Self::arc(centre, radius, u, w, 0.0, std::f64::consts::TAU)
    }

    /// Straight lines through `points`, in order (at least two points, consecutive points
    /// distinct).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for fewer than two points,
    /// [`KinematicsError::DegeneratePath`] for a repeated point; see [`Path::new`].
    pub fn polyline(points: &[Vector3<f64>]) -> Result<Self> {
        if points.len() < 2 {
            return Err(KinematicsError::Parameter(ParameterError {
                name: "polyline points",
                value: points.len() as f64,
                reason: "a polyline needs at least two points",
            }));
        }
        Self::new(
            points
                .windows(2)
                .map(|w| Segment::Line {
                    start: w[0],
                    end: w[1],
                })
                .collect(),
        )
    }

    /// The closed rectangular path of sec. 4.3.2 (fig. 4.7a) in the `X_p Y_p` plane of its
    /// path frame, centred on the origin `O_p`: `length` (m) along `X_p`, `width` (m) along
    /// `Y_p`. It starts at the corner `(-L/2, -W/2, 0)` and runs counter-clockwise about
    /// `Z_p` (the thesis does not say where its path starts; the choice only shifts time).
    ///
    /// # Errors
    /// [`KinematicsError::Parameter`] for a side outside
    /// [`LENGTH_DOMAIN_M`](crate::parameter::LENGTH_DOMAIN_M).
    pub fn rectangle(length: f64, width: f64) -> Result<Self> {
        let hl = 0.5 * ensure_length("L", length)?;
        let hw = 0.5 * ensure_length("W", width)?;
        Self::polyline(&[
            Vector3::new(-hl, -hw, 0.0),
            Vector3::new(hl, -hw, 0.0),
            Vector3::new(hl, hw, 0.0),
            Vector3::new(-hl, hw, 0.0),
            Vector3::new(-hl, -hw, 0.0),
        ])
    }

    /// Total arc length (m).
    #[must_use]
    pub fn length(&self) -> f64 {
        self.ends.last().copied().unwrap_or(0.0)
    }

    /// The segments, in order.
    #[must_use]
    pub fn segments(&self) -> &[Segment] {
        &self.segments
    }

    /// Arc length at the start of segment `k` (m); `length()` for `k >= segments().len()`.
    #[must_use]
    pub fn segment_start(&self, k: usize) -> f64 {
        match k {
            0 => 0.0,
            _ => self
                .ends
                .get(k - 1)
                .copied()
                .unwrap_or_else(|| self.length()),
        }
    }

    /// Index of the segment that holds arc length `s` (clamped to the path).
    fn segment_index(&self, s: f64) -> usize {
        let k = self.ends.partition_point(|&end| end < s);
        k.min(self.segments.len() - 1)
    }

    /// Position, unit tangent and curvature vector at arc length `s` (m), clamped to
    /// `[0, length]`. At a junction the point belongs to the segment that ends there.
    ///
    /// # Errors
    /// [`KinematicsError::NonFinite`] for a non-finite `s`.
    pub fn point(&self, s: f64) -> Result<PathPoint> {
        ensure_finite("arc length", &[s])?;
        let s = s.clamp(0.0, self.length());
        let k = self.segment_index(s);
        let start = self.segment_start(k);
        let mut point = self.segments[k].point((s - start).min(self.segments[k].length()));
        point.s = s;
        Ok(point)
    }

    /// Whether the tangent is continuous at the junction between segments `k - 1` and `k`
    /// (to 1e-9 rad).
    #[must_use]
    pub fn is_smooth_at(&self, k: usize) -> bool {
        if k == 0 || k >= self.segments.len() {
            return true;
        }
        let before = self.segments[k - 1].point(self.segments[k - 1].length());
        let after = self.segments[k].point(0.0);
        (before.tangent - after.tangent).norm() <= 1e-9
    }

    /// Size of the path for tolerances: its length, or the largest coordinate if larger.
    fn size(&self) -> f64 {
        let largest = self
            .segments
            .iter()
            .map(|s| s.point(0.0).position.amax())
            .fold(0.0, f64::max);
        self.length().max(largest)
    }
}
