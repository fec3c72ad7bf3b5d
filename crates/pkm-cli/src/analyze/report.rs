//! The report of `pkm analyze`: Markdown, SVG figures (section maps, workspace plots) and
//! CSV/JSON data, from an [`Analysis`].

use std::fmt::Write as _;

use pkm::kinematics::chain::ChainMechanism;
use pkm::kinematics::chain::{ChainModel, OperationalSpace};
use pkm::kinematics::skeleton::Skeletal;
use pkm::kinematics::{CoordinateKind, Mechanism, RegularShape};
use pkm_report::drawing::Overlay;
use pkm_report::svg::{HeatMap, Plot, Series, Style};
use pkm_report::{Report, markdown_table};
use serde_json::json;

use super::compute::{Analysis, NEAR_SINGULAR, Point, Section, coordinate_names};
use crate::error::Result;

/// Figure size (px).
const FIGURE: (f64, f64) = (640.0, 520.0);

/// The characteristic length of the normalized Jacobian (eq. 2.31), or that it is not used
/// because every coordinate is an angle (a pointing mechanism with revolute actuators).
fn characteristic_length<const N: usize>(m: &ChainMechanism<N>) -> String {
    let mut kinds = m.operational_kinds().into_iter().chain(m.joint_kinds());
    if kinds.all(|k| k == CoordinateKind::Angular) {
        "no characteristic length (every coordinate is an angle)".to_owned()
    } else {
        format!(
            "characteristic length {:.4} m",
            m.model().characteristic_length()
        )
    }
}

/// Names and units of the operational coordinates of a mechanism.
struct Coordinates {
    names: &'static [&'static str],
    units: Vec<&'static str>,
}

impl Coordinates {
    fn of<const N: usize>(m: &ChainMechanism<N>) -> Self {
        Self {
            names: coordinate_names(m.model().space()),
            units: m.operational_kinds().iter().map(|&k| unit(k)).collect(),
        }
    }

    fn label(&self, j: usize) -> String {
        format!("{} [{}]", self.names[j], self.units[j])
    }

    /// `x = 0.1000 m, y = ...` for the pose `x`.
    fn pose(&self, x: &[f64]) -> String {
        x.iter()
            .enumerate()
            .map(|(j, v)| format!("{} = {v:.4} {}", self.names[j], self.units[j]))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

fn unit(kind: CoordinateKind) -> &'static str {
    match kind {
        CoordinateKind::Linear => "m",
        CoordinateKind::Angular => "rad",
    }
}

fn fmt_list(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|x| format!("{x:.4}")).collect();
    format!("({})", items.join(", "))
}

/// Smallest, mean and largest of `values` (`None` when empty).
fn stats(values: impl Iterator<Item = f64>) -> Option<(f64, f64, f64)> {
    let (mut lo, mut hi, mut sum, mut n) = (f64::INFINITY, f64::NEG_INFINITY, 0.0, 0usize);
    for v in values {
        lo = lo.min(v);
        hi = hi.max(v);
        sum += v;
        n += 1;
    }
    (n > 0).then(|| (lo, sum / n as f64, hi))
}

/// The points of one section.
fn section_points<const N: usize>(s: &Section<N>) -> impl Iterator<Item = &Point<N>> {
    s.cells.iter().flatten().flatten()
}

/// The CSV of poses: the coordinates, the actuated joints, `1/kappa` and the singularity
/// distances (empty fields where a cell is unreachable).
fn points_csv<'a, const N: usize>(
    c: &Coordinates,
    rows: impl Iterator<Item = (Vec<f64>, Option<&'a Point<N>>)>,
) -> String {
    let mut csv = String::new();
    let mut header: Vec<String> = (0..N)
        .map(|j| format!("{}_{}", c.names[j], c.units[j]))
        .collect();
    header.extend((0..N).map(|i| format!("q{}", i + 1)));
    header.extend(["inverse_condition", "parallel_distance", "serial_distance"].map(String::from));
    let _ = writeln!(csv, "{}", header.join(","));
    for (x, p) in rows {
        let mut fields: Vec<String> = x.iter().map(f64::to_string).collect();
        match p {
            Some(p) => {
                fields.extend(p.q.iter().map(f64::to_string));
                fields.push(p.inverse_condition.to_string());
                fields.push(p.singularity.parallel.to_string());
                fields.push(p.singularity.serial.to_string());
            }
            None => fields.extend(std::iter::repeat_n(String::new(), N + 3)),
        }
        let _ = writeln!(csv, "{}", fields.join(","));
    }
    csv
}

/// The outline of the regular region in the section plane `axes`, if the region spans it.
fn outline<const N: usize>(a: &Analysis<N>, axes: [usize; 2]) -> Option<Vec<[f64; 2]>> {
    let (search, result) = &a.regular;
    let r = result.radius?;
    let (shape_axes, round): (&[usize], bool) = match &search.shape {
        RegularShape::Disc { axes } => (axes, true),
        RegularShape::Square { axes } => (axes, false),
        RegularShape::Sphere { axes } => (axes, true),
        RegularShape::Cube { axes } => (axes, false),
    };
    if !(shape_axes.contains(&axes[0]) && shape_axes.contains(&axes[1])) {
        return None;
    }
    let (cx, cy) = (search.centre[axes[0]], search.centre[axes[1]]);
    Some(if round {
        (0..=64)
            .map(|k| {
                let t = std::f64::consts::TAU * f64::from(k) / 64.0;
                [cx + r * t.cos(), cy + r * t.sin()]
            })
            .collect()
    } else {
        vec![
            [cx - r, cy - r],
            [cx + r, cy - r],
            [cx + r, cy + r],
            [cx - r, cy + r],
            [cx - r, cy - r],
        ]
    })
}

/// The drawing `mechanism.svg` of `m` at home in the analysed working mode, with the regular
/// region's outline in the `x y` plane (through home) when the region spans `x` and `y`.
fn drawing<const N: usize>(
    m: &ChainMechanism<N>,
    a: &Analysis<N>,
    r: &mut Report,
    md: &mut String,
) -> Result<()> {
    let skeleton = m.skeleton(&a.home.x, &a.home.q)?;
    let title = format!(
        "{} at home, working mode {}",
        m.model().description().name,
        a.mode.0
    );
    let mut d = pkm_thesis::drawings::drawing(&title, &skeleton);
    if m.model().space() != OperationalSpace::Pointing {
        let z = if skeleton.planar { 0.0 } else { a.home.x[2] };
        if let Some(points) = outline(a, [0, 1]) {
            d.overlays.push(Overlay {
                name: "regular workspace (section through home)".to_owned(),
                points: points.iter().map(|p| [p[0], p[1], z]).collect(),
                closed: true,
            });
        }
    }
    r.add_file("mechanism.svg", d.to_svg(FIGURE.0, FIGURE.1))?;
    md.push_str("![the mechanism at home](mechanism.svg)\n\n");
    Ok(())
}

/// The report and the JSON summary of an analysis of `m` read from `file`.
pub fn report<const N: usize>(
    file: &str,
    m: &ChainMechanism<N>,
    a: &Analysis<N>,
) -> Result<(Report, serde_json::Value)> {
    let model: &ChainModel = m.model();
    let c = Coordinates::of(m);
    let mut r = Report::new();
    let mut md = String::new();
    let md = &mut md;
    let (search, regular) = &a.regular;
    let spanned_names: Vec<&str> = a.spanned.iter().map(|&j| c.names[j]).collect();
    let _ = writeln!(
        md,
        "# Analysis of {} ({file})\n\n\
         {:?} operational space ({N} coordinates: {}), {} legs, {}. Everything below is in working mode {}{} (bit `i` is the sign of `B_ii`).\n\n\
         Home: {}; actuated joints {}; `1/kappa` = {:.4}; singularity distances: parallel \
         {:.4}, serial {:.4}.\n",
        model.description().name,
        model.space(),
        c.names.join(", "),
        model.legs().len(),
        characteristic_length(m),
        a.mode.0,
        if a.mode_chosen {
            ", the best-conditioned at home among the modes that reach it within the joint limits"
        } else {
            ", as set"
        },
        c.pose(a.home.x.as_slice()),
        fmt_list(a.home.q.as_slice()),
        a.home.inverse_condition,
        a.home.singularity.parallel,
        a.home.singularity.serial,
    );
    drawing(m, a, &mut r, md)?;
    // reachable workspace
    let step = a.grid_step;
    let dim = a.spanned.len();
    let measure = a.reachable.len() as f64 * step.powi(dim as i32);
    let measure_unit = match (c.units[a.spanned[0]], dim) {
        ("m", 2) => "m^2",
        ("m", _) => "m^3",
        (_, _) => "rad^2",
    };
    let bounds: Vec<(usize, f64, f64)> = a
        .spanned
        .iter()
        .map(|&j| {
            let (lo, hi) = a
                .reachable
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                    (l.min(p.x[j]), h.max(p.x[j]))
                });
            (j, lo, hi)
        })
        .collect();
    let _ = writeln!(
        md,
        "## Reachable workspace\n\n\
         A grid of {} poses ({} per axis, step {step:.4}) over home +- {:.4} along {}, the \
         other coordinates at home: {} are reachable within the joint limits ({:.1} %), \
         about {measure:.4} {measure_unit}. Bounding box of the reachable poses:\n",
        a.grid_poses,
        a.resolution,
        a.half_width,
        spanned_names.join(", "),
        a.reachable.len(),
        100.0 * a.reachable.len() as f64 / a.grid_poses as f64,
    );
    let rows: Vec<Vec<String>> = bounds
        .iter()
        .map(|&(j, lo, hi)| {
            let (lo, hi) = if lo <= hi {
                (lo, hi)
            } else {
                (f64::NAN, f64::NAN)
            };
            vec![c.label(j), format!("{lo:.4}"), format!("{hi:.4}")]
        })
        .collect();
    r.add_file(
        "reachable.csv",
        points_csv(
            &c,
            a.reachable
                .iter()
                .map(|p| (p.x.as_slice().to_vec(), Some(p))),
        ),
    )?;
    let _ = writeln!(
        md,
        "{}\nData: [reachable.csv](reachable.csv).\n",
        markdown_table(&["coordinate", "min", "max"], &rows)
    );
    // regular workspace
    let orientation = if search.orientations.is_empty() {
        "at the home orientation".to_owned()
    } else {
        let o = &search.orientations[0];
        format!(
            "for every orientation of {} within +- {:.4} rad ({} samples each)",
            search
                .orientations
                .iter()
                .map(|o| c.names[o.axis])
                .collect::<Vec<_>>()
                .join(", "),
            o.half_range,
            o.samples
        )
    };
    let radius = match regular.radius {
        Some(r) => format!("radius **{r:.4}** {}", c.units[a.spanned[0]]),
        None => "none: the condition fails at home".to_owned(),
    };
    let _ = writeln!(
        md,
        "## Regular workspace\n\n\
         The largest {:?} around home on a lattice of step {:.4} (at most {:.4}) where every pose is reachable with `1/kappa >= {}` {orientation}: {radius} \
         ({} poses evaluated{}).\n",
        a.shape,
        search.step,
        search.max_radius,
        a.min_inverse_condition,
        regular.evaluations,
        match &regular.failure {
            Some(x) => format!("; first failing pose {}", c.pose(x.as_slice())),
            None => "; no pose failed up to the largest radius".to_owned(),
        }
    );
    // sections: 1/kappa and singularity proximity
    let mut proximity = Vec::new();
    let mut sections_json = Vec::new();
    let mut maps = String::new();
    for s in &a.sections {
        let [i, j] = s.axes;
        let tag = format!("{}_{}", c.names[i], c.names[j]);
        let heat = |title: &str, label: &str, pick: &dyn Fn(&Point<N>) -> f64| HeatMap {
            title: format!(
                "{title}, section {}-{} through home",
                c.names[i], c.names[j]
            ),
            x_label: c.label(i),
            y_label: c.label(j),
            value_label: label.to_owned(),
            xs: s.xs.clone(),
            ys: s.ys.clone(),
            values: s
                .cells
                .iter()
                .map(|row| row.iter().map(|p| p.as_ref().map(pick)).collect())
                .collect(),
        };
        r.add_file(
            format!("kappa_{tag}.svg"),
            heat("1/kappa", "1/kappa", &|p| p.inverse_condition).to_svg(FIGURE.0, FIGURE.1),
        )?;
        r.add_file(
            format!("singularity_{tag}.svg"),
            heat("Parallel singularity distance", "1/kappa(A)", &|p| {
                p.singularity.parallel
            })
            .to_svg(FIGURE.0, FIGURE.1),
        )?;
        let mut series = vec![Series {
            name: "reachable".into(),
            points: section_points(s).map(|p| [p.x[i], p.x[j]]).collect(),
            style: Style::Markers,
        }];
        if let Some(points) = outline(a, s.axes) {
            series.push(Series {
                name: format!("regular ({:?})", a.shape).to_lowercase(),
                points,
                style: Style::Line,
            });
        }
        r.add_file(
            format!("workspace_{tag}.svg"),
            Plot {
                title: format!(
                    "Workspace, section {}-{} through home",
                    c.names[i], c.names[j]
                ),
                x_label: c.label(i),
                y_label: c.label(j),
                series,
            }
            .to_svg(FIGURE.0, FIGURE.1),
        )?;
        let rows = s.ys.iter().zip(&s.cells).flat_map(|(&y, row)| {
            s.xs.iter().zip(row).map(move |(&x, p)| {
                let mut pose = a.home.x;
                pose[i] = x;
                pose[j] = y;
                (pose.as_slice().to_vec(), p.as_ref())
            })
        });
        r.add_file(format!("section_{tag}.csv"), points_csv(&c, rows))?;
        let cells = s.xs.len() * s.ys.len();
        let reached = section_points(s).count();
        let ci = stats(section_points(s).map(|p| p.inverse_condition));
        let par = stats(section_points(s).map(|p| p.singularity.parallel));
        let ser = stats(section_points(s).map(|p| p.singularity.serial));
        let near = section_points(s)
            .filter(|p| p.singularity.parallel.min(p.singularity.serial) < NEAR_SINGULAR)
            .count();
        let f = |v: Option<(f64, f64, f64)>, k: usize| {
            v.map_or("n/a".to_owned(), |t| format!("{:.4}", [t.0, t.1, t.2][k]))
        };
        proximity.push(vec![
            tag.replace('_', "-"),
            format!("{reached} / {cells}"),
            f(ci, 0),
            f(ci, 1),
            f(ci, 2),
            f(par, 0),
            f(ser, 0),
            format!("{near}"),
        ]);
        let _ = writeln!(
            maps,
            "![1/kappa {tag}](kappa_{tag}.svg)\n![workspace {tag}](workspace_{tag}.svg)\n\
             ![singularity {tag}](singularity_{tag}.svg)\n\nData: [section_{tag}.csv](section_{tag}.csv).\n"
        );
        let finite =
            |v: Option<(f64, f64, f64)>| v.map(|t| json!({"min": t.0, "mean": t.1, "max": t.2}));
        sections_json.push(json!({
            "axes": [c.names[i], c.names[j]],
            "cells": cells,
            "reachable": reached,
            "inverse_condition": finite(ci),
            "parallel_distance": finite(par),
            "serial_distance": finite(ser),
            "near_singular": near,
        }));
    }
    let _ = writeln!(
        md,
        "## 1/kappa and singularity proximity over sections\n\n\
         Sections through home over every pair of {} ({} x {} cells over the reachable grid \
         poses and one grid step around them, the other coordinates at home). `1/kappa` is that of the normalized Jacobian (eq. 2.31); the singularity \
         distances are the inverse condition numbers of the dimensionless `A` (parallel) and \
         `B` (serial); a cell is near a singularity below {NEAR_SINGULAR}. Crossed cells are \
         unreachable.\n\n{}\n{maps}",
        spanned_names.join(", "),
        a.sections.first().map_or(0, |s| s.xs.len()),
        a.sections.first().map_or(0, |s| s.ys.len()),
        markdown_table(
            &[
                "section",
                "reachable cells",
                "min 1/kappa",
                "mean 1/kappa",
                "max 1/kappa",
                "min parallel distance",
                "min serial distance",
                "cells near a singularity",
            ],
            &proximity
        ),
    );
    // joint ranges
    let mut ranges_csv =
        String::from("leg,coordinate,joint,actuated,unit,min,max,limit_min,limit_max\n");
    let rows: Vec<Vec<String>> = a
        .ranges
        .iter()
        .map(|g| {
            let unit = if g.angular { "rad" } else { "m" };
            let (lmin, lmax) = g.limits.unwrap_or((f64::NAN, f64::NAN));
            let _ = writeln!(
                ranges_csv,
                "{},{},{},{},{unit},{},{},{},{}",
                g.leg, g.coordinate, g.joint, g.actuated, g.min, g.max, lmin, lmax
            );
            vec![
                format!("{}", g.leg),
                format!("{}", g.coordinate),
                format!("{}", g.joint),
                if g.actuated { "actuated" } else { "passive" }.to_owned(),
                format!("{:.4} .. {:.4} {unit}", g.min, g.max),
                g.limits
                    .map_or(String::new(), |(lo, hi)| format!("{lo:.4} .. {hi:.4}")),
            ]
        })
        .collect();
    r.add_file("joint_ranges.csv", ranges_csv)?;
    let _ = writeln!(
        md,
        "## Joint ranges\n\n\
         Over the {} reachable grid poses: every coordinate of every leg (legs and joints \
         0-based, symmetric copies expanded; angles as solved, in (-pi, pi]).\n\n{}\n\
         Data: [joint_ranges.csv](joint_ranges.csv).\n",
        a.reachable.len(),
        markdown_table(
            &["leg", "coordinate", "joint", "", "range", "limits"],
            &rows
        )
    );
    // assembly modes
    let mut fk_csv = String::new();
    let _ = writeln!(
        fk_csv,
        "{},distance_to_home,inverse_condition,parallel_distance,serial_distance",
        (0..N)
            .map(|j| format!("{}_{}", c.names[j], c.units[j]))
            .collect::<Vec<_>>()
            .join(",")
    );
    let rows: Vec<Vec<String>> = a
        .assembly_modes
        .iter()
        .enumerate()
        .map(|(k, f)| {
            let (par, ser) = f
                .singularity
                .map_or((f64::NAN, f64::NAN), |s| (s.parallel, s.serial));
            let _ = writeln!(
                fk_csv,
                "{},{},{},{par},{ser}",
                f.x.iter().map(f64::to_string).collect::<Vec<_>>().join(","),
                f.distance_to_home,
                f.inverse_condition
            );
            vec![
                format!("{k}"),
                fmt_list(f.x.as_slice()),
                format!("{:.2e}", f.distance_to_home),
                format!("{:.4}", f.inverse_condition),
                format!("{par:.4}"),
                format!("{ser:.4}"),
            ]
        })
        .collect();
    r.add_file("assembly_modes.csv", fk_csv)?;
    let _ = writeln!(
        md,
        "## Assembly modes at home\n\n\
         Forward kinematics at the actuated joints of home, {}: {} assembly modes found \
         ({}).\n\n\
         {}\nData: [assembly_modes.csv](assembly_modes.csv).\n",
        fmt_list(a.home.q.as_slice()),
        a.assembly_modes.len(),
        if m.forward_kinematics_is_exact(&a.home.q) {
            "in closed form: every one is assembled, and none is missed"
        } else {
            "multistart Newton: every one is assembled, that none is missed is not proven"
        },
        markdown_table(
            &[
                "mode",
                &format!("pose ({})", c.names.join(", ")),
                "distance to home",
                "1/kappa",
                "parallel distance",
                "serial distance",
            ],
            &rows
        )
    );
    let summary = json!({
        "mechanism": model.description().name,
        "file": file,
        "space": format!("{:?}", model.space()).to_lowercase(),
        "coordinates": c.names,
        "working_mode": a.mode.0,
        "home": {
            "pose": a.home.x.as_slice(),
            "joints": a.home.q.as_slice(),
            "inverse_condition": a.home.inverse_condition,
            "parallel_distance": a.home.singularity.parallel,
            "serial_distance": a.home.singularity.serial,
        },
        "reachable": {
            "axes": spanned_names,
            "half_width": a.half_width,
            "step": step,
            "grid_poses": a.grid_poses,
            "reachable_poses": a.reachable.len(),
            "measure": measure,
            "bounds": bounds.iter().map(|&(_, lo, hi)| [lo, hi]).collect::<Vec<_>>(),
        },
        "regular": {
            "shape": format!("{:?}", a.shape).to_lowercase(),
            "min_inverse_condition": a.min_inverse_condition,
            "radius": regular.radius,
            "step": search.step,
            "centre": search.centre.as_slice(),
            "evaluations": regular.evaluations,
        },
        "sections": sections_json,
        "joint_ranges": a.ranges.iter().map(|g| json!({
            "leg": g.leg, "coordinate": g.coordinate, "joint": g.joint,
            "actuated": g.actuated, "min": g.min, "max": g.max,
            "limits": g.limits.map(|(lo, hi)| [lo, hi]),
        })).collect::<Vec<_>>(),
        "assembly_modes": a.assembly_modes.iter().map(|f| json!({
            "pose": f.x.as_slice(),
            "distance_to_home": f.distance_to_home,
            "inverse_condition": f.inverse_condition,
        })).collect::<Vec<_>>(),
    });
    r.add_file("analysis.json", serde_json::to_string_pretty(&summary)?)?;
    let _ = writeln!(md, "Summary: [analysis.json](analysis.json).");
    r.markdown = std::mem::take(md);
    Ok((r, summary))
}
