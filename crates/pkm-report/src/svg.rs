//! SVG plots: axes with ticks and labels, line and marker series, a legend, scatter
//! matrices with correlation coefficients (thesis figs. 2.8, 2.9, 2.11, 4.19 and 4.22) and
//! heat maps with a colour scale (figs. 4.13-4.16).
//!
//! Every series is written as one `<g class="series">` group, so a test (or a reader) can
//! parse the file and count the plotted series and points.

use std::fmt::Write;

/// Colours of successive series.
const PALETTE: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Markers only (a scatter plot).
    Markers,
    /// A polyline through the points in order.
    Line,
    /// Larger hollow markers, for highlighted points (e.g. reference designs).
    Highlight,
}

/// One data series.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    /// Legend text.
    pub name: String,
    /// Points `(x, y)`; non-finite points are skipped.
    pub points: Vec<[f64; 2]>,
    /// How it is drawn.
    pub style: Style,
}

/// A 2-D plot.
#[derive(Clone, Debug, PartialEq)]
pub struct Plot {
    /// Title above the plot.
    pub title: String,
    /// Label of the horizontal axis.
    pub x_label: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// The series, drawn in order.
    pub series: Vec<Series>,
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Data range `[lo, hi]` of values, widened by 5 % (or to a unit interval when flat).
fn range(values: impl Iterator<Item = f64>) -> [f64; 2] {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return [0.0, 1.0];
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        return [lo - 0.5, hi + 0.5];
    }
    let pad = 0.05 * (hi - lo);
    [lo - pad, hi + pad]
}

/// About five "nice" tick values in `[lo, hi]`.
fn ticks(lo: f64, hi: f64) -> Vec<f64> {
    let raw = (hi - lo) / 5.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A drawing area of the SVG: pixel box and data ranges.
struct Frame {
    left: f64,
    top: f64,
    width: f64,
    height: f64,
    xr: [f64; 2],
    yr: [f64; 2],
}

impl Frame {
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        (
            self.left + (p[0] - self.xr[0]) / (self.xr[1] - self.xr[0]) * self.width,
            self.top + self.height - (p[1] - self.yr[0]) / (self.yr[1] - self.yr[0]) * self.height,
        )
    }

    fn series(&self, out: &mut String, s: &Series, colour: &str, radius: f64) {
        let pts: Vec<(f64, f64)> = s
            .points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .map(|&p| self.px(p))
            .collect();
        let _ = write!(
            out,
            "<g class=\"series\" data-name=\"{}\">",
            escape(&s.name)
        );
        match s.style {
            Style::Line => {
                let path: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.2},{y:.2}")).collect();
                let _ = write!(
                    out,
                    "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\" points=\"{}\"/>",
                    path.join(" ")
                );
            }
            Style::Markers | Style::Highlight => {
                let (r, fill, stroke) = match s.style {
                    Style::Highlight => (2.5 * radius, "none", 2.0),
                    _ => (radius, colour, 0.0),
                };
                for (x, y) in pts {
                    let _ = write!(
                        out,
                        "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{r:.1}\" fill=\"{fill}\" stroke=\"{colour}\" stroke-width=\"{stroke}\"/>"
                    );
                }
            }
        }
        out.push_str("</g>\n");
    }

    /// The title above the frame.
    fn title(&self, out: &mut String, title: &str) {
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"24\" font-size=\"15\" text-anchor=\"middle\">{}</text>",
            self.left + 0.5 * self.width,
            escape(title)
        );
    }

    /// The axis labels: `x_label` under the frame (`height`: of the document), `y_label`
    /// turned left of it.
    fn labels(&self, out: &mut String, height: f64, x_label: &str, y_label: &str) {
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"13\" text-anchor=\"middle\">{}</text>",
            self.left + 0.5 * self.width,
            height - 20.0,
            escape(x_label)
        );
        let _ = writeln!(
            out,
            "<text transform=\"translate(20 {:.1}) rotate(-90)\" font-size=\"13\" text-anchor=\"middle\">{}</text>",
            self.top + 0.5 * self.height,
            escape(y_label)
        );
    }

    fn axes(&self, out: &mut String, labels: bool) {
        let _ = writeln!(
            out,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"none\" stroke=\"black\"/>",
            self.left, self.top, self.width, self.height
        );
        if !labels {
            return;
        }
        for t in ticks(self.xr[0], self.xr[1]) {
            let (x, y) = self.px([t, self.yr[0]]);
            let _ = writeln!(
                out,
                "<line x1=\"{x:.2}\" y1=\"{y:.2}\" x2=\"{x:.2}\" y2=\"{:.2}\" stroke=\"black\"/><text x=\"{x:.2}\" y=\"{:.2}\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
                y + 5.0,
                y + 18.0,
                fmt_tick(t)
            );
        }
        for t in ticks(self.yr[0], self.yr[1]) {
            let (x, y) = self.px([self.xr[0], t]);
            let _ = writeln!(
                out,
                "<line x1=\"{:.2}\" y1=\"{y:.2}\" x2=\"{x:.2}\" y2=\"{y:.2}\" stroke=\"black\"/><text x=\"{:.2}\" y=\"{:.2}\" font-size=\"11\" text-anchor=\"end\">{}</text>",
                x - 5.0,
                x - 8.0,
                y + 4.0,
                fmt_tick(t)
            );
        }
    }
}

fn fmt_tick(t: f64) -> String {
    if t == 0.0 || (1e-3..1e5).contains(&t.abs()) {
        format!("{}", (t * 1e6).round() / 1e6)
    } else {
        format!("{t:.1e}")
    }
}

impl Plot {
    /// The plot as an SVG document of `width` x `height` pixels; each series is a
    /// `<g class="series">` element.
    #[must_use]
    pub fn to_svg(&self, width: f64, height: f64) -> String {
        let frame = Frame {
            left: 80.0,
            top: 40.0,
            width: (width - 240.0).max(10.0),
            height: (height - 100.0).max(10.0),
            xr: range(
                self.series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p[0])),
            ),
            yr: range(
                self.series
                    .iter()
                    .flat_map(|s| s.points.iter().map(|p| p[1])),
            ),
        };
        let mut out = header(width, height);
        frame.title(&mut out, &self.title);
        frame.axes(&mut out, true);
        frame.labels(&mut out, height, &self.x_label, &self.y_label);
        for (i, s) in self.series.iter().enumerate() {
            let colour = PALETTE[i % PALETTE.len()];
            frame.series(&mut out, s, colour, 3.0);
            let (lx, ly) = (
                frame.left + frame.width + 20.0,
                frame.top + 10.0 + 20.0 * i as f64,
            );
            let _ = writeln!(
                out,
                "<rect x=\"{lx:.1}\" y=\"{:.1}\" width=\"12\" height=\"12\" fill=\"{colour}\"/><text x=\"{:.1}\" y=\"{ly:.1}\" font-size=\"12\">{}</text>",
                ly - 10.0,
                lx + 18.0,
                escape(&s.name)
            );
        }
        out.push_str("</svg>\n");
        out
    }
}

fn header(width: f64, height: f64) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    )
}

/// A scatter matrix of `columns` (each a variable's samples, all the same length) named by
/// `names`, as in fig. 2.11: scatter plots above the diagonal, the Pearson correlation
/// coefficients `correlation[i][j]` below it, and a histogram of each variable on the
/// diagonal. `cell` is the size of one cell (px).
#[must_use]
pub fn scatter_matrix(
    names: &[&str],
    columns: &[Vec<f64>],
    correlation: &[Vec<f64>],
    cell: f64,
) -> String {
    let n = columns.len().min(names.len());
    let margin = 30.0;
    let size = margin + cell * n as f64 + 10.0;
    let mut out = header(size, size);
    let ranges: Vec<[f64; 2]> = columns.iter().map(|c| range(c.iter().copied())).collect();
    for (i, &yr) in ranges.iter().enumerate().take(n) {
        for (j, &xr) in ranges.iter().enumerate().take(n) {
            let frame = Frame {
                left: margin + cell * j as f64 + 3.0,
                top: margin + cell * i as f64 + 3.0,
                width: cell - 6.0,
                height: cell - 6.0,
                xr,
                yr,
            };
            frame.axes(&mut out, false);
            if i < j {
                let points = columns[j]
                    .iter()
                    .zip(&columns[i])
                    .map(|(&x, &y)| [x, y])
                    .collect();
                let s = Series {
                    name: format!("{} vs {}", names[i], names[j]),
                    points,
                    style: Style::Markers,
                };
                frame.series(&mut out, &s, PALETTE[0], 1.5);
            } else if i > j {
                let c = correlation
                    .get(i)
                    .and_then(|r| r.get(j))
                    .copied()
                    .unwrap_or(f64::NAN);
                let _ = writeln!(
                    out,
                    "<text class=\"correlation\" x=\"{:.1}\" y=\"{:.1}\" font-size=\"{:.0}\" text-anchor=\"middle\">{c:.3}</text>",
                    frame.left + 0.5 * frame.width,
                    frame.top + 0.5 * frame.height + 5.0,
                    (cell / 6.0).clamp(8.0, 16.0)
                );
            } else {
                histogram(&mut out, &frame, &columns[i]);
                let _ = writeln!(
                    out,
                    "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"12\" text-anchor=\"middle\">{}</text>",
                    frame.left + 0.5 * frame.width,
                    frame.top + 14.0,
                    escape(names[i])
                );
            }
        }
    }
    out.push_str("</svg>\n");
    out
}

/// A 10-bin histogram of `values` filling `frame`.
fn histogram(out: &mut String, frame: &Frame, values: &[f64]) {
    const BINS: usize = 10;
    let mut counts = [0usize; BINS];
    for &v in values.iter().filter(|v| v.is_finite()) {
        let t = (v - frame.xr[0]) / (frame.xr[1] - frame.xr[0]);
        counts[((t * BINS as f64) as usize).min(BINS - 1)] += 1;
    }
    let max = counts.iter().copied().max().unwrap_or(0).max(1) as f64;
    let w = frame.width / BINS as f64;
    for (k, &c) in counts.iter().enumerate() {
        let h = 0.8 * frame.height * c as f64 / max;
        let _ = write!(
            out,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{h:.2}\" fill=\"#aec7e8\"/>",
            frame.left + w * k as f64,
            frame.top + frame.height - h,
            w
        );
    }
    out.push('\n');
}

/// A heat map (thesis figs. 4.13-4.16): a grid of cells coloured by value on a blue-to-red
/// scale with its legend; cells without a value (infeasible or unreachable placements) are
/// grey and crossed.
///
/// Each cell is one `<rect class="cell">` (`class="cell infeasible"` without a value), so a
/// test can parse the file and count them.
#[derive(Clone, Debug, PartialEq)]
pub struct HeatMap {
    /// Title above the map.
    pub title: String,
    /// Label of the horizontal axis.
    pub x_label: String,
    /// Label of the vertical axis.
    pub y_label: String,
    /// Label of the colour scale (the value and its unit).
    pub value_label: String,
    /// Cell centres along the horizontal axis, increasing.
    pub xs: Vec<f64>,
    /// Cell centres along the vertical axis, increasing.
    pub ys: Vec<f64>,
    /// `values[j][i]` at `(xs[i], ys[j])`; `None` (or a non-finite value) marks an
    /// infeasible cell. Missing rows or columns count as infeasible.
    pub values: Vec<Vec<Option<f64>>>,
}

/// Colour of `t` in `[0, 1]` on a blue (low) - yellow - red (high) scale.
fn colour_scale(t: f64) -> String {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let stops = [
        (49.0, 54.0, 149.0),
        (255.0, 255.0, 191.0),
        (165.0, 0.0, 38.0),
    ];
    let (a, b, u) = if t < 0.5 {
        (stops[0], stops[1], 2.0 * t)
    } else {
        (stops[1], stops[2], 2.0 * t - 1.0)
    };
    let mix = |p: f64, q: f64| (p + (q - p) * u).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        mix(a.0, b.0),
        mix(a.1, b.1),
        mix(a.2, b.2)
    )
}

/// Cell edges around increasing centres (midpoints, the ends mirrored; a single centre
/// gets a unit-wide cell).
fn cell_edges(centres: &[f64]) -> Vec<f64> {
    match centres {
        [] => Vec::new(),
        [c] => vec![c - 0.5, c + 0.5],
        _ => {
            let n = centres.len();
            let mut edges = Vec::with_capacity(n + 1);
            edges.push(centres[0] - 0.5 * (centres[1] - centres[0]));
            edges.extend(centres.windows(2).map(|w| 0.5 * (w[0] + w[1])));
            edges.push(centres[n - 1] + 0.5 * (centres[n - 1] - centres[n - 2]));
            edges
        }
    }
}

impl HeatMap {
    /// The value at cell `(i, j)` if it is finite.
    fn value(&self, i: usize, j: usize) -> Option<f64> {
        self.values
            .get(j)
            .and_then(|row| row.get(i))
            .copied()
            .flatten()
            .filter(|v| v.is_finite())
    }

    /// The map as an SVG document of `width` x `height` pixels.
    #[must_use]
    pub fn to_svg(&self, width: f64, height: f64) -> String {
        let (xe, ye) = (cell_edges(&self.xs), cell_edges(&self.ys));
        let span = |e: &[f64]| match (e.first(), e.last()) {
            (Some(&a), Some(&b)) if b > a => [a, b],
            _ => [0.0, 1.0],
        };
        let frame = Frame {
            left: 80.0,
            top: 40.0,
            width: (width - 200.0).max(10.0),
            height: (height - 100.0).max(10.0),
            xr: span(&xe),
            yr: span(&ye),
        };
        let finite = (0..self.ys.len())
            .flat_map(|j| (0..self.xs.len()).map(move |i| (i, j)))
            .filter_map(|(i, j)| self.value(i, j));
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        let mut out = header(width, height);
        frame.title(&mut out, &self.title);
        out.push_str("<g class=\"cells\">\n");
        for j in 0..self.ys.len() {
            for i in 0..self.xs.len() {
                let (x0, y1) = frame.px([xe[i], ye[j]]);
                let (x1, y0) = frame.px([xe[i + 1], ye[j + 1]]);
                let (w, h) = (x1 - x0, y1 - y0);
                match self.value(i, j) {
                    Some(v) => {
                        let _ = write!(
                            out,
                            "<rect class=\"cell\" x=\"{x0:.2}\" y=\"{y0:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"{}\"><title>{v:.6}</title></rect>",
                            colour_scale(scale(v))
                        );
                    }
                    None => {
                        let _ = write!(
                            out,
                            "<rect class=\"cell infeasible\" x=\"{x0:.2}\" y=\"{y0:.2}\" width=\"{w:.2}\" height=\"{h:.2}\" fill=\"#d9d9d9\"/><path d=\"M{x0:.2},{y0:.2}L{x1:.2},{y1:.2}M{x0:.2},{y1:.2}L{x1:.2},{y0:.2}\" stroke=\"#737373\" stroke-width=\"0.5\"/>"
                        );
                    }
                }
            }
            out.push('\n');
        }
        out.push_str("</g>\n");
        frame.axes(&mut out, true);
        frame.labels(&mut out, height, &self.x_label, &self.y_label);
        self.legend(&mut out, &frame, [lo, hi]);
        out.push_str("</svg>\n");
        out
    }

    /// The colour bar right of the map, from `range[0]` (bottom) to `range[1]` (top), and the
    /// infeasible swatch.
    fn legend(&self, out: &mut String, frame: &Frame, range: [f64; 2]) {
        const STEPS: usize = 32;
        let left = frame.left + frame.width + 20.0;
        let h = frame.height / STEPS as f64;
        out.push_str("<g class=\"colour-scale\">");
        for k in 0..STEPS {
            let t = (k as f64 + 0.5) / STEPS as f64;
            let _ = write!(
                out,
                "<rect x=\"{left:.1}\" y=\"{:.2}\" width=\"16\" height=\"{:.2}\" fill=\"{}\"/>",
                frame.top + frame.height - (k + 1) as f64 * h,
                h + 0.3,
                colour_scale(t)
            );
        }
        if range[0].is_finite() && range[1].is_finite() {
            for (v, y) in [
                (range[1], frame.top + 10.0),
                (range[0], frame.top + frame.height),
            ] {
                let _ = write!(
                    out,
                    "<text x=\"{:.1}\" y=\"{y:.1}\" font-size=\"11\">{}</text>",
                    left + 20.0,
                    fmt_tick((v * 1e4).round() / 1e4)
                );
            }
        }
        let _ = writeln!(
            out,
            "<text transform=\"translate({:.1} {:.1}) rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">{}</text><rect x=\"{left:.1}\" y=\"{:.1}\" width=\"16\" height=\"10\" fill=\"#d9d9d9\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\">infeasible</text></g>",
            left + 90.0,
            frame.top + 0.5 * frame.height,
            escape(&self.value_label),
            frame.top + frame.height + 20.0,
            left + 20.0,
            frame.top + frame.height + 29.0
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn count(svg: &str, pattern: &str) -> usize {
        svg.matches(pattern).count()
    }

    #[test]
    fn plot_has_one_group_per_series_and_one_marker_per_point() {
        let plot = Plot {
            title: "front <test>".to_string(),
            x_label: "m_t [kg]".to_string(),
            y_label: "R_w [m]".to_string(),
            series: vec![
                Series {
                    name: "ours".to_string(),
                    points: vec![[1.0, 2.0], [2.0, 3.0], [f64::NAN, 1.0]],
                    style: Style::Markers,
                },
                Series {
                    name: "line".to_string(),
                    points: vec![[1.0, 2.0], [3.0, 4.0]],
                    style: Style::Line,
                },
                Series {
                    name: "thesis".to_string(),
                    points: vec![[1.5, 2.5]],
                    style: Style::Highlight,
                },
            ],
        };
        let svg = plot.to_svg(640.0, 480.0);
        assert!(svg.starts_with("<?xml") && svg.trim_end().ends_with("</svg>"));
        assert_eq!(count(&svg, "<g class=\"series\""), 3);
        assert_eq!(count(&svg, "<circle"), 3); // two finite markers + one highlight
        assert_eq!(count(&svg, "<polyline"), 1);
        assert!(svg.contains("front &lt;test&gt;"));
        // balanced groups: a cheap well-formedness check
        assert_eq!(count(&svg, "<g "), count(&svg, "</g>"));
    }

    #[test]
    fn scatter_matrix_has_scatters_above_and_correlations_below() {
        let cols = vec![
            vec![1.0, 2.0, 3.0],
            vec![2.0, 4.0, 6.5],
            vec![3.0, 1.0, 2.0],
        ];
        let corr = vec![
            vec![1.0, 0.99, -0.5],
            vec![0.99, 1.0, -0.4],
            vec![-0.5, -0.4, 1.0],
        ];
        let svg = scatter_matrix(&["a", "b", "c"], &cols, &corr, 120.0);
        assert_eq!(count(&svg, "<g class=\"series\""), 3);
        assert_eq!(count(&svg, "class=\"correlation\""), 3);
        assert!(svg.contains(">0.990<") && svg.contains(">-0.500<") && svg.contains(">-0.400<"));
    }

    #[test]
    fn ticks_are_inside_the_range() {
        let t = ticks(0.13, 1.72);
        assert!(t.len() >= 3 && t.iter().all(|&v| (0.13..=1.72).contains(&v)));
    }
    #[test]
    fn heat_map_has_one_cell_per_grid_point_and_marks_infeasible_ones() {
        let map = HeatMap {
            title: "E_t".into(),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            value_label: "E_t [J]".into(),
            xs: vec![-0.1, 0.0, 0.1],
            ys: vec![0.0, 0.5],
            values: vec![
                vec![Some(1.0), Some(2.0), None],
                vec![Some(f64::NAN), Some(4.0)], // a short row: the last cell is missing
            ],
        };
        let svg = map.to_svg(500.0, 400.0);
        assert_eq!(count(&svg, "<rect class=\"cell"), 6);
        assert_eq!(count(&svg, "class=\"cell infeasible\""), 3);
        assert_eq!(count(&svg, "<title>"), 3);
        assert!(svg.contains("class=\"colour-scale\"") && svg.contains("E_t [J]"));
        // the lowest value is blue, the highest red
        assert!(svg.contains(&format!("fill=\"{}\"><title>1.000000", colour_scale(0.0))));
        assert!(svg.contains(&format!("fill=\"{}\"><title>4.000000", colour_scale(1.0))));
        assert_eq!(count(&svg, "<g "), count(&svg, "</g>"));
        assert_eq!(cell_edges(&[0.0, 1.0, 3.0]), vec![-0.5, 0.5, 2.0, 4.0]);
    }
}
