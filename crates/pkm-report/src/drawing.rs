//! Mechanism drawings: a machine at one pose as SVG, legs and platform drawn as links and
//! joints with the usual symbols by kind, actuated joints marked, with optional overlays (a
//! regular workspace, a placed path) and a tool.
//!
//! A [`Drawing`] is plain data (points in m, in the base frame), filled by the caller from a
//! mechanism's skeleton; this crate knows no mechanism. A planar drawing is one top view with
//! axis values; a spatial one has the three orthographic views (top, front, side) and an
//! isometric one, all at the same scale, with a scale bar.
//!
//! Symbols: R a hollow circle, P a slider box along its axis on its guide (the line from the
//! fixed end to the slider), U a circle with a cross, S a filled dot, C a box with a circle, Pa
//! the two long sides of the parallelogram. Actuated joints are red. Each view is a
//! `<g class="view">` whose `data-origin`, `data-scale`, `data-u` and `data-v` give its
//! projection: the point `p` (m) is drawn at `(ox + s u.p, oy - s v.p)` px. Each joint is a
//! `<g class="joint">` (with `data-kind`, `data-leg`, `data-joint`, `data-actuated`) whose
//! symbol is a `<g class="symbol" transform="translate(x y)">` at the joint's `to` point and
//! whose guide (P, C, Pa) is a `<line class="guide">` from its `from` point, so a test can
//! read every joint's position back.

use std::fmt::Write;

use crate::svg::{
    LABEL_FONT, LEGEND_FONT, Layout, PALETTE, PLOT_TICKS, TITLE_FONT, escape, header, text_width,
};

/// Kind of a drawn joint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum JointSymbol {
    /// Revolute: a hollow circle.
    Revolute,
    /// Prismatic: a slider box along the axis.
    Prismatic,
    /// Universal: a circle with a cross.
    Universal,
    /// Spherical: a filled dot.
    Spherical,
    /// Cylindrical: a box with a circle.
    Cylindrical,
    /// Parallelogram: its two long sides.
    Parallelogram,
}

impl JointSymbol {
    /// The joint's letter: `R`, `P`, `U`, `S`, `C`, `Pa` (the `data-kind` of its group).
    #[must_use]
    pub fn letter(self) -> &'static str {
        match self {
            Self::Revolute => "R",
            Self::Prismatic => "P",
            Self::Universal => "U",
            Self::Spherical => "S",
            Self::Cylindrical => "C",
            Self::Parallelogram => "Pa",
        }
    }
}

/// One joint (m, base frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrawnJoint {
    /// Its symbol.
    pub symbol: JointSymbol,
    /// Where the joint starts: a guide's fixed end, a parallelogram's near side; the centre
    /// of the others.
    pub from: [f64; 3],
    /// Where the next body starts: the slider, the far side; the centre of the others.
    pub to: [f64; 3],
    /// Unit axis (the slider's direction for P and C, the hinges for Pa); zero if none.
    pub axis: [f64; 3],
    /// Whether it is actuated (drawn red).
    pub actuated: bool,
}

/// One leg: links `base -> joints[0].from`, `joints[k].to -> joints[k + 1].from`, ...,
/// `joints[last].to -> end`.
#[derive(Clone, Debug, PartialEq)]
pub struct DrawnLeg {
    /// Base mount (m).
    pub base: [f64; 3],
    /// Its joints from the base to the platform.
    pub joints: Vec<DrawnJoint>,
    /// Attachment on the platform (m).
    pub end: [f64; 3],
}

/// A named polyline or polygon drawn over the machine (m).
#[derive(Clone, Debug, PartialEq)]
pub struct Overlay {
    /// Legend text.
    pub name: String,
    /// Its points.
    pub points: Vec<[f64; 3]>,
    /// Whether it is a closed polygon (a workspace) or an open polyline (a path).
    pub closed: bool,
}

/// A mechanism at one pose.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    /// Title above the views.
    pub title: String,
    /// Whether to draw one top view (planar mechanisms) or four views.
    pub planar: bool,
    /// The legs.
    pub legs: Vec<DrawnLeg>,
    /// Platform outline (a polygon; one point for a point platform).
    pub platform: Vec<[f64; 3]>,
    /// Tool segment `[mount, tip]`, if any.
    pub tool: Option<[[f64; 3]; 2]>,
    /// Overlays, drawn under the machine in order.
    pub overlays: Vec<Overlay>,
}

/// One projection: screen right `u` and screen up `v` (unit, orthogonal).
#[derive(Clone, Copy, Debug, PartialEq)]
struct View {
    name: &'static str,
    caption: &'static str,
    u: [f64; 3],
    v: [f64; 3],
}

const S2: f64 = std::f64::consts::FRAC_1_SQRT_2;
/// `1 / sqrt(6)`.
const S6: f64 = 0.408_248_290_463_863;

const TOP: View = View {
    name: "top",
    caption: "top (x right, y up)",
    u: [1.0, 0.0, 0.0],
    v: [0.0, 1.0, 0.0],
};
const FRONT: View = View {
    name: "front",
    caption: "front (x right, z up)",
    u: [1.0, 0.0, 0.0],
    v: [0.0, 0.0, 1.0],
};
const SIDE: View = View {
    name: "side",
    caption: "side (y right, z up)",
    u: [0.0, 1.0, 0.0],
    v: [0.0, 0.0, 1.0],
};
/// Seen from `(1, 1, 1)`: `u = (-1, 1, 0) / sqrt 2`, `v = (-1, -1, 2) / sqrt 6`.
const ISOMETRIC: View = View {
    name: "isometric",
    caption: "isometric",
    u: [-S2, S2, 0.0],
    v: [-S6, -S6, 2.0 * S6],
};

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A view placed on the page: `p` goes to `(ox + s u.p, oy - s v.p)` px.
struct Placed {
    view: View,
    origin: [f64; 2],
    scale: f64,
}

impl Placed {
    fn px(&self, p: [f64; 3]) -> (f64, f64) {
        (
            self.origin[0] + self.scale * dot(self.view.u, p),
            self.origin[1] - self.scale * dot(self.view.v, p),
        )
    }

    /// Pixel direction (unit, y down) of the model direction `d`, if it is not seen end-on.
    fn direction(&self, d: [f64; 3]) -> Option<(f64, f64)> {
        let (x, y) = (dot(self.view.u, d), -dot(self.view.v, d));
        let n = x.hypot(y);
        (n > 1e-6 * (dot(d, d).sqrt())).then(|| (x / n, y / n))
    }
}

/// Red of actuated joints, and the ink of the others.
const ACTUATED: &str = "#d62728";
const INK: &str = "#222222";

impl Drawing {
    /// Every point of the drawing (m): legs, platform, tool, overlays.
    fn points(&self) -> impl Iterator<Item = [f64; 3]> + '_ {
        self.legs
            .iter()
            .flat_map(|l| {
                std::iter::once(l.base)
                    .chain(l.joints.iter().flat_map(|j| [j.from, j.to]))
                    .chain(std::iter::once(l.end))
            })
            .chain(self.platform.iter().copied())
            .chain(self.tool.into_iter().flatten())
            .chain(self.overlays.iter().flat_map(|o| o.points.iter().copied()))
            .filter(|p| p.iter().all(|c| c.is_finite()))
    }

    /// Range `[lo, hi]` of `u.p` over the drawing, widened by 8 % (a unit interval when
    /// empty, a 0.1 m one when flat).
    fn extent(&self, u: [f64; 3]) -> [f64; 2] {
        let (lo, hi) = self
            .points()
            .map(|p| dot(u, p))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        if !(lo.is_finite() && hi.is_finite()) {
            return [-0.5, 0.5];
        }
        let pad = (0.08 * (hi - lo)).max(0.05);
        [lo - pad, hi + pad]
    }

    /// Legend entries: the actuated-joint marker, then the overlays and the tool.
    fn legend(&self) -> Vec<(String, &'static str)> {
        let mut entries = vec![("actuated joint".to_owned(), ACTUATED)];
        for (i, o) in self.overlays.iter().enumerate() {
            entries.push((o.name.clone(), PALETTE[(i + 2) % PALETTE.len()]));
        }
        if self.tool.is_some() {
            entries.push(("tool".to_owned(), PALETTE[4]));
        }
        entries
    }

    /// Width (px) the legend needs right of the views.
    fn legend_width(&self) -> f64 {
        self.legend()
            .iter()
            .map(|(name, _)| 18.0 + text_width(name, LEGEND_FONT))
            .fold(0.0, f64::max)
            + 30.0
    }

    /// The drawing as an SVG document of at least `width` x `height` px, larger where a text
    /// would not fit.
    #[must_use]
    pub fn to_svg(&self, width: f64, height: f64) -> String {
        if self.planar {
            self.top_view_svg(width, height)
        } else {
            self.views_svg(&[TOP, FRONT, SIDE, ISOMETRIC], width, height)
        }
    }

    fn top_view_svg(&self, width: f64, height: f64) -> String {
        let data = [self.extent(TOP.u), self.extent(TOP.v)];
        let layout = Layout {
            title: &self.title,
            x_label: "x [m]",
            y_label: "y [m]",
            right: self.legend_width(),
            min_frame_height: 20.0 * self.legend().len() as f64,
        };
        // equal scales on both axes: widen the range of the axis with room to spare, then
        // fit again (the tick values, hence the margins, follow the ranges)
        let (mut xr, mut yr) = (data[0], data[1]);
        let (mut frame, mut w, mut h) = layout.fit(width, height, xr, yr);
        for _ in 0..3 {
            let scale = (frame.width / (data[0][1] - data[0][0]))
                .min(frame.height / (data[1][1] - data[1][0]));
            let widen = |r: [f64; 2], px: f64| {
                let (c, half) = (0.5 * (r[0] + r[1]), 0.5 * px / scale);
                [c - half, c + half]
            };
            xr = widen(data[0], frame.width);
            yr = widen(data[1], frame.height);
            (frame, w, h) = layout.fit(width, height, xr, yr);
        }
        let scale = frame.width / (xr[1] - xr[0]);
        frame.yr = {
            let (c, half) = (0.5 * (yr[0] + yr[1]), 0.5 * frame.height / scale);
            [c - half, c + half]
        };
        frame.xr = xr;
        let placed = Placed {
            view: TOP,
            origin: [
                frame.left - frame.xr[0] * scale,
                frame.top + frame.height + frame.yr[0] * scale,
            ],
            scale,
        };
        let mut out = header(w, h);
        frame.title(&mut out, &self.title, w);
        frame.axes(&mut out, Some(PLOT_TICKS));
        frame.labels(&mut out, h, "x [m]", "y [m]");
        self.view(&mut out, &placed);
        self.legend_svg(&mut out, frame.left + frame.width + 20.0, frame.top);
        out.push_str("</svg>\n");
        out
    }

    /// The top and isometric views side by side (a planar machine: its top view, as
    /// [`to_svg`](Self::to_svg)): the compact form, e.g. for the detail panel of an
    /// [`Explorer`](crate::explorer::Explorer) with many rows, at half the size of the four
    /// views.
    #[must_use]
    pub fn to_svg_top_and_isometric(&self, width: f64, height: f64) -> String {
        if self.planar {
            self.top_view_svg(width, height)
        } else {
            self.views_svg(&[TOP, ISOMETRIC], width, height)
        }
    }

    /// `views` in square cells, two per row, at one scale, with the legend and a scale bar
    /// on the right.
    fn views_svg(&self, views: &[View], width: f64, height: f64) -> String {
        const GAP: f64 = 30.0;
        let rows = views.len().div_ceil(2) as f64;
        let legend = self.legend_width();
        let title_width = text_width(&self.title, TITLE_FONT) + 20.0;
        let caption_width = views
            .iter()
            .map(|v| text_width(v.caption, LABEL_FONT))
            .fold(0.0, f64::max)
            + 10.0;
        // a square cell per view; the page grows to hold the title and the legend
        let cell = ((width - legend - 3.0 * GAP) / 2.0)
            .min((height - 60.0 - (rows + 1.0) * GAP) / rows)
            .max(caption_width)
            .max(120.0);
        let w = (3.0 * GAP + 2.0 * cell + legend)
            .max(title_width)
            .max(width);
        let h = (60.0 + (rows + 1.0) * GAP + rows * cell).max(height);
        // one scale for every view: the largest extent fits its cell
        let extents: Vec<[[f64; 2]; 2]> = views
            .iter()
            .map(|v| [self.extent(v.u), self.extent(v.v)])
            .collect();
        let span = extents
            .iter()
            .flatten()
            .map(|r| r[1] - r[0])
            .fold(0.0, f64::max);
        let scale = (cell - 20.0) / span;
        let mut out = header(w, h);
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"24\" font-size=\"{TITLE_FONT}\" text-anchor=\"middle\">{}</text>",
            0.5 * (w - legend).max(title_width),
            escape(&self.title)
        );
        for (k, (view, ext)) in views.iter().zip(&extents).enumerate() {
            let left = GAP + (k % 2) as f64 * (cell + GAP);
            let top = 40.0 + GAP + (k / 2) as f64 * (cell + GAP);
            let centre = [0.5 * (ext[0][0] + ext[0][1]), 0.5 * (ext[1][0] + ext[1][1])];
            let placed = Placed {
                view: *view,
                origin: [
                    left + 0.5 * cell - scale * centre[0],
                    top + 0.5 * cell + scale * centre[1],
                ],
                scale,
            };
            let _ = writeln!(
                out,
                "<rect x=\"{left:.1}\" y=\"{top:.1}\" width=\"{cell:.1}\" height=\"{cell:.1}\" fill=\"none\" stroke=\"#bbbbbb\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{LABEL_FONT}\" text-anchor=\"middle\">{}</text>",
                left + 0.5 * cell,
                top - 6.0,
                view.caption
            );
            self.view(&mut out, &placed);
        }
        let right = 3.0 * GAP + 2.0 * cell - 10.0;
        self.legend_svg(&mut out, right, 40.0 + GAP);
        scale_bar(
            &mut out,
            right,
            40.0 + GAP + 20.0 * self.legend().len() as f64 + 20.0,
            scale,
        );
        out.push_str("</svg>\n");
        out
    }

    /// One view of the machine.
    fn view(&self, out: &mut String, placed: &Placed) {
        let v = placed.view;
        let _ = writeln!(
            out,
            "<g class=\"view\" data-view=\"{}\" data-origin=\"{:.4} {:.4}\" data-scale=\"{:.6}\" data-u=\"{} {} {}\" data-v=\"{} {} {}\">",
            v.name,
            placed.origin[0],
            placed.origin[1],
            placed.scale,
            v.u[0],
            v.u[1],
            v.u[2],
            v.v[0],
            v.v[1],
            v.v[2]
        );
        let path = |points: &[[f64; 3]]| -> String {
            points
                .iter()
                .map(|&p| {
                    let (x, y) = placed.px(p);
                    format!("{x:.2},{y:.2}")
                })
                .collect::<Vec<_>>()
                .join(" ")
        };
        for (i, o) in self.overlays.iter().enumerate() {
            let colour = PALETTE[(i + 2) % PALETTE.len()];
            let (tag, fill) = if o.closed {
                ("polygon", format!("{colour}\" fill-opacity=\"0.15"))
            } else {
                ("polyline", "none".to_owned())
            };
            let _ = writeln!(
                out,
                "<{tag} class=\"overlay\" data-name=\"{}\" points=\"{}\" fill=\"{fill}\" stroke=\"{colour}\" stroke-width=\"1.5\"/>",
                escape(&o.name),
                path(&o.points)
            );
        }
        for leg in &self.legs {
            // base -> first joint, each joint's `to` -> the next one's `from`, last -> end;
            // the joints' own segments (guides, parallelograms) are drawn by the joints
            let starts = std::iter::once(leg.base).chain(leg.joints.iter().map(|j| j.to));
            let ends = leg
                .joints
                .iter()
                .map(|j| j.from)
                .chain(std::iter::once(leg.end));
            let mut d = String::new();
            for (a, b) in starts.zip(ends) {
                let ((x1, y1), (x2, y2)) = (placed.px(a), placed.px(b));
                let _ = write!(d, "M{x1:.2},{y1:.2}L{x2:.2},{y2:.2}");
            }
            let _ = writeln!(
                out,
                "<path class=\"link\" d=\"{d}\" fill=\"none\" stroke=\"{INK}\" stroke-width=\"2\" stroke-linecap=\"round\"/>"
            );
        }
        match self.platform.as_slice() {
            [] => {}
            [p] => {
                let (x, y) = placed.px(*p);
                let _ = writeln!(
                    out,
                    "<rect class=\"platform\" x=\"{:.2}\" y=\"{:.2}\" width=\"10\" height=\"10\" fill=\"#9ecae1\" stroke=\"{INK}\"/>",
                    x - 5.0,
                    y - 5.0
                );
            }
            points => {
                let _ = writeln!(
                    out,
                    "<polygon class=\"platform\" points=\"{}\" fill=\"#9ecae1\" fill-opacity=\"0.6\" stroke=\"{INK}\" stroke-width=\"2\"/>",
                    path(points)
                );
            }
        }
        for (i, leg) in self.legs.iter().enumerate() {
            for (k, j) in leg.joints.iter().enumerate() {
                joint(out, placed, j, i, k);
            }
        }
        if let Some([mount, tip]) = self.tool {
            let ((x1, y1), (x2, y2)) = (placed.px(mount), placed.px(tip));
            let _ = writeln!(
                out,
                "<line class=\"tool\" x1=\"{x1:.2}\" y1=\"{y1:.2}\" x2=\"{x2:.2}\" y2=\"{y2:.2}\" stroke=\"{}\" stroke-width=\"3\"/><circle cx=\"{x2:.2}\" cy=\"{y2:.2}\" r=\"3\" fill=\"{}\"/>",
                PALETTE[4], PALETTE[4]
            );
        }
        out.push_str("</g>\n");
    }

    /// The legend, its first entry at `(left, top)`.
    fn legend_svg(&self, out: &mut String, left: f64, top: f64) {
        for (i, (name, colour)) in self.legend().iter().enumerate() {
            let y = top + 10.0 + 20.0 * i as f64;
            let _ = writeln!(
                out,
                "<rect x=\"{left:.1}\" y=\"{:.1}\" width=\"12\" height=\"12\" fill=\"{colour}\"/><text x=\"{:.1}\" y=\"{y:.1}\" font-size=\"{LEGEND_FONT}\">{}</text>",
                y - 10.0,
                left + 18.0,
                escape(name)
            );
        }
    }
}

/// A scale bar of a round length (about 60 px at `scale` px/m) with its length, at
/// `(left, y)`.
fn scale_bar(out: &mut String, left: f64, y: f64, scale: f64) {
    let raw = 60.0 / scale;
    let mag = 10f64.powf(raw.log10().floor());
    let length = [1.0, 2.0, 5.0]
        .iter()
        .map(|m| m * mag)
        .rfind(|l| *l <= raw)
        .unwrap_or(mag);
    let px = length * scale;
    let _ = writeln!(
        out,
        "<g class=\"scale-bar\"><line x1=\"{left:.1}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"{INK}\" stroke-width=\"2\"/><text x=\"{left:.1}\" y=\"{:.1}\" font-size=\"{LEGEND_FONT}\">{} m</text></g>",
        left + px,
        y + 16.0,
        (length * 1e6).round() / 1e6
    );
}

/// One joint's group: its guide (P, C, Pa) and its symbol at `to`.
fn joint(out: &mut String, placed: &Placed, j: &DrawnJoint, leg: usize, index: usize) {
    let colour = if j.actuated { ACTUATED } else { INK };
    let _ = write!(
        out,
        "<g class=\"joint\" data-kind=\"{}\" data-leg=\"{leg}\" data-joint=\"{index}\" data-actuated=\"{}\">",
        j.symbol.letter(),
        j.actuated
    );
    let (fx, fy) = placed.px(j.from);
    let (tx, ty) = placed.px(j.to);
    match j.symbol {
        JointSymbol::Prismatic | JointSymbol::Cylindrical => {
            let _ = write!(
                out,
                "<line class=\"guide\" x1=\"{fx:.2}\" y1=\"{fy:.2}\" x2=\"{tx:.2}\" y2=\"{ty:.2}\" stroke=\"{colour}\" stroke-width=\"1\" stroke-dasharray=\"4 2\"/>"
            );
        }
        JointSymbol::Parallelogram => {
            // the long sides, offset across the bar in the plane normal to the hinges
            let bar = sub(j.to, j.from);
            let across = cross(j.axis, bar);
            let offset = placed
                .direction(across)
                .map_or((0.0, 0.0), |(x, y)| (4.0 * x, 4.0 * y));
            for s in [-1.0, 1.0] {
                let _ = write!(
                    out,
                    "<line class=\"guide\" x1=\"{:.2}\" y1=\"{:.2}\" x2=\"{:.2}\" y2=\"{:.2}\" stroke=\"{colour}\" stroke-width=\"1.5\"/>",
                    fx + s * offset.0,
                    fy + s * offset.1,
                    tx + s * offset.0,
                    ty + s * offset.1
                );
            }
        }
        _ => {}
    }
    let angle = placed
        .direction(j.axis)
        .map_or(0.0, |(x, y)| y.atan2(x).to_degrees());
    let _ = write!(
        out,
        "<g class=\"symbol\" transform=\"translate({tx:.2} {ty:.2})\">"
    );
    let box_ = |out: &mut String| {
        let _ = write!(
            out,
            "<rect x=\"-9\" y=\"-5\" width=\"18\" height=\"10\" transform=\"rotate({angle:.1})\" fill=\"white\" stroke=\"{colour}\" stroke-width=\"1.5\"/>"
        );
    };
    let circle = |out: &mut String, r: f64, fill: &str| {
        let _ = write!(
            out,
            "<circle r=\"{r}\" fill=\"{fill}\" stroke=\"{colour}\" stroke-width=\"1.5\"/>"
        );
    };
    match j.symbol {
        JointSymbol::Revolute => circle(out, 4.5, "white"),
        JointSymbol::Prismatic => box_(out),
        JointSymbol::Universal => {
            circle(out, 5.0, "white");
            let _ = write!(
                out,
                "<path d=\"M-3.5,-3.5L3.5,3.5M-3.5,3.5L3.5,-3.5\" stroke=\"{colour}\" stroke-width=\"1.2\"/>"
            );
        }
        JointSymbol::Spherical => circle(out, 4.5, colour),
        JointSymbol::Cylindrical => {
            box_(out);
            circle(out, 3.0, "white");
        }
        JointSymbol::Parallelogram => circle(out, 2.5, colour),
    }
    out.push_str("</g></g>\n");
}

/// A joint read back from a drawing by [`read_joints`]: its view, leg, index, kind, and the
/// model coordinates `(u.p, v.p)` (m) of its symbol (`to`) and of its guide's start (`from`).
#[derive(Clone, Debug, PartialEq)]
pub struct ReadJoint {
    /// `data-view` of its view (`top`, `front`, `side`, `isometric`).
    pub view: String,
    /// Leg index.
    pub leg: usize,
    /// Joint index in the leg.
    pub joint: usize,
    /// `data-kind` (`R`, `P`, ...).
    pub kind: String,
    /// Whether it is drawn as actuated.
    pub actuated: bool,
    /// `(u.to, v.to)` (m).
    pub to: [f64; 2],
    /// `(u.from, v.from)` (m) of the first guide line, for P, C and Pa.
    pub from: Option<[f64; 2]>,
}

/// Every joint of an SVG written by [`Drawing::to_svg`], its drawn pixel positions taken back
/// to model coordinates through its view's projection (`data-origin`, `data-scale`): a
/// check that a drawing puts each joint where the kinematics say.
#[must_use]
pub fn read_joints(svg: &str) -> Vec<ReadJoint> {
    let attribute = |tag: &str, name: &str| -> Option<String> {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        let end = tag[start..].find('"')? + start;
        Some(tag[start..end].to_owned())
    };
    let numbers = |text: &str| -> Vec<f64> {
        text.split([' ', ',', '(', ')'])
            .filter_map(|c| c.parse().ok())
            .collect()
    };
    let mut out = Vec::new();
    for view in svg.split("<g class=\"view\"").skip(1) {
        let Some(tag_end) = view.find('>') else {
            continue;
        };
        let tag = &view[..tag_end];
        let (Some(name), Some(origin), Some(scale)) = (
            attribute(tag, "data-view"),
            attribute(tag, "data-origin").map(|o| numbers(&o)),
            attribute(tag, "data-scale").and_then(|s| s.parse::<f64>().ok()),
        ) else {
            continue;
        };
        let [ox, oy] = origin[..] else {
            continue;
        };
        let model = |x: f64, y: f64| [(x - ox) / scale, (oy - y) / scale];
        for joint in view.split("<g class=\"joint\"").skip(1) {
            let body = joint.split("</g></g>").next().unwrap_or(joint);
            let number =
                |tag: &str, name: &str| attribute(tag, name).and_then(|v| v.parse::<f64>().ok());
            let index = |name: &str| attribute(joint, name).and_then(|v| v.parse::<usize>().ok());
            let to = body
                .find("translate(")
                .map(|i| numbers(body[i + 10..].split(')').next().unwrap_or("")))
                .filter(|v| v.len() == 2);
            let Some(to) = to else {
                continue;
            };
            let from = body.find("<line class=\"guide\"").and_then(|i| {
                let line = &body[i..];
                Some(model(number(line, "x1")?, number(line, "y1")?))
            });
            out.push(ReadJoint {
                view: name.clone(),
                leg: index("data-leg").unwrap_or(usize::MAX),
                joint: index("data-joint").unwrap_or(usize::MAX),
                kind: attribute(joint, "data-kind").unwrap_or_default(),
                actuated: attribute(joint, "data-actuated").as_deref() == Some("true"),
                to: model(to[0], to[1]),
                from,
            });
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::svg::overflowing_text;

    fn leg(base: [f64; 3], slider: [f64; 3], end: [f64; 3]) -> DrawnLeg {
        DrawnLeg {
            base,
            joints: vec![
                DrawnJoint {
                    symbol: JointSymbol::Prismatic,
                    from: base,
                    to: slider,
                    axis: [1.0, 0.0, 0.0],
                    actuated: true,
                },
                DrawnJoint {
                    symbol: JointSymbol::Revolute,
                    from: slider,
                    to: slider,
                    axis: [0.0, 0.0, 1.0],
                    actuated: false,
                },
                DrawnJoint {
                    symbol: JointSymbol::Spherical,
                    from: end,
                    to: end,
                    axis: [0.0; 3],
                    actuated: false,
                },
            ],
            end,
        }
    }

    fn drawing(planar: bool) -> Drawing {
        Drawing {
            title: "a machine with a title longer than a small drawing is wide".into(),
            planar,
            legs: vec![
                leg([-1.0, 0.0, 0.0], [-0.4, 0.0, 0.0], [0.0, 0.2, 0.3]),
                leg([1.0, 0.5, 0.0], [0.7, 0.5, 0.0], [0.1, 0.3, 0.3]),
            ],
            platform: vec![[0.0, 0.2, 0.3], [0.1, 0.3, 0.3]],
            tool: Some([[0.05, 0.25, 0.3], [0.05, 0.25, 0.1]]),
            overlays: vec![Overlay {
                name: "regular workspace of a long name".into(),
                points: vec![[0.0, 0.0, 0.0], [0.2, 0.0, 0.0], [0.2, 0.2, 0.0]],
                closed: true,
            }],
        }
    }

    /// The joints read back through each view's projection are where they were put, to
    /// the 0.01 px rounding of the coordinates.
    #[test]
    fn joints_read_back_where_they_are() {
        for (planar, compact) in [(true, false), (false, false), (true, true), (false, true)] {
            let d = drawing(planar);
            let svg = if compact {
                d.to_svg_top_and_isometric(300.0, 200.0)
            } else {
                d.to_svg(300.0, 200.0)
            };
            assert!(
                overflowing_text(&svg).is_empty(),
                "{:?}",
                overflowing_text(&svg)
            );
            let joints = read_joints(&svg);
            let views = match (planar, compact) {
                (true, _) => 1,
                (false, true) => 2,
                (false, false) => 4,
            };
            assert_eq!(joints.len(), views * 6);
            if compact && !planar {
                assert!(
                    joints
                        .iter()
                        .all(|j| j.view == "top" || j.view == "isometric")
                );
            }
            for j in &joints {
                let view = [TOP, FRONT, SIDE, ISOMETRIC]
                    .into_iter()
                    .find(|v| v.name == j.view)
                    .unwrap();
                let drawn = d.legs[j.leg].joints[j.joint];
                assert_eq!(j.kind, drawn.symbol.letter());
                assert_eq!(j.actuated, drawn.actuated);
                let expected = [dot(view.u, drawn.to), dot(view.v, drawn.to)];
                let tolerance = 0.01 / svg_scale(&svg, &j.view);
                assert!((j.to[0] - expected[0]).abs() <= tolerance, "{j:?}");
                assert!((j.to[1] - expected[1]).abs() <= tolerance, "{j:?}");
                if drawn.symbol == JointSymbol::Prismatic {
                    let from = j.from.unwrap();
                    assert!((from[0] - dot(view.u, drawn.from)).abs() <= tolerance);
                    assert!((from[1] - dot(view.v, drawn.from)).abs() <= tolerance);
                }
            }
            assert_eq!(svg.matches("class=\"overlay\"").count(), views);
            assert_eq!(svg.matches("<g ").count(), svg.matches("</g>").count());
        }
    }

    fn svg_scale(svg: &str, view: &str) -> f64 {
        let tag = format!("data-view=\"{view}\"");
        let at = svg.find(&tag).unwrap();
        let rest = &svg[at..];
        let start = rest.find("data-scale=\"").unwrap() + 12;
        rest[start..start + rest[start..].find('"').unwrap()]
            .parse()
            .unwrap()
    }

    /// The top view has the same scale on both axes: a unit square stays square.
    #[test]
    fn the_top_view_keeps_the_aspect_ratio() {
        let mut d = drawing(true);
        d.overlays[0].points = vec![
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let svg = d.to_svg(800.0, 300.0);
        let start = svg.find("class=\"overlay\"").unwrap();
        let points = &svg[start..];
        let points = &points[points.find("points=\"").unwrap() + 8..];
        let v: Vec<f64> = points[..points.find('"').unwrap()]
            .split([' ', ','])
            .map(|c| c.parse().unwrap())
            .collect();
        let (w, h) = ((v[2] - v[0]).abs(), (v[5] - v[3]).abs());
        assert!((w - h).abs() < 0.02 && w > 10.0, "{w} x {h}");
    }
}
