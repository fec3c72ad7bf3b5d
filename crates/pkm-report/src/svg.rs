//! SVG plots: axes with ticks and labels, line and marker series, a legend, scatter
//! matrices with correlation coefficients (thesis figs. 2.8, 2.9, 2.11, 4.19 and 4.22) and
//! heat maps with a colour scale (figs. 4.13-4.16).
//!
//! Every series is written as one `<g class="series">` group, so a test (or a reader) can
//! parse the file and count the plotted series and points.
//!
//! Layouts are sized from their text: each text is given a width of [`CHAR_WIDTH_EM`] of its
//! font size per character (a generous bound for sans-serif fonts), and the document grows
//! until every legend entry, title, label and tick value fits. [`overflowing_text`] checks a
//! finished document against its view box with the same rule.

use std::fmt::Write;

/// Colours of successive series.
pub(crate) const PALETTE: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf",
];

/// Width of one character, in units of the font size, assumed by the layouts and by
/// [`overflowing_text`] (sans-serif averages about 0.5; digits are 0.56 in Helvetica).
pub const CHAR_WIDTH_EM: f64 = 0.6;

/// Estimated width (px) of `text` at `font` px.
pub(crate) fn text_width(text: &str, font: f64) -> f64 {
    text.chars().count() as f64 * CHAR_WIDTH_EM * font
}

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

pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Data range `[lo, hi]` of values, widened by 5 % (or to a unit interval when flat).
pub(crate) fn range(values: impl Iterator<Item = f64>) -> [f64; 2] {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return [0.0, 1.0];
    }
    if hi - lo <= f64::EPSILON * hi.abs().max(1.0) {
        // half a unit either side, or 5 % of the value where half a unit is lost in it (1e31)
        let pad = if hi + 0.5 > lo - 0.5 {
            0.5
        } else {
            0.05 * hi.abs()
        };
        return [(lo - pad).max(f64::MIN), (hi + pad).min(f64::MAX)];
    }
    // halves, so that the span of data near +-f64::MAX does not overflow (the same numbers
    // otherwise: halving is exact)
    let pad = 0.1 * (hi * 0.5 - lo * 0.5);
    [(lo - pad).max(f64::MIN), (hi + pad).min(f64::MAX)]
}

/// About `count` "nice" tick values in `[lo, hi]`.
fn ticks_about(lo: f64, hi: f64, count: f64) -> Vec<f64> {
    let raw = (hi * 0.5 - lo * 0.5) / count * 2.0;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let (first, last) = ((lo / step).ceil(), (hi / step).floor());
    // a span so narrow that its step underflows (a grid spaced 1e-320 apart) has no ticks
    // (it gave an endless list: 0 for every i64)
    if !(step > 0.0 && step.is_finite() && last - first <= 4.0 * count) {
        return Vec::new();
    }
    (first as i64..=last as i64)
        .map(|k| k as f64 * step)
        .filter(|t| t.is_finite())
        .collect()
}

/// Tick values of a frame: their font size (px) and about how many per axis.
#[derive(Clone, Copy)]
pub(crate) struct Ticks {
    font: f64,
    count: f64,
}

/// The largest width or height of a document (px): a larger (or infinite) size asked for is
/// lowered to it, so that no coordinate overflows.
const MAX_DOCUMENT_PX: f64 = 1e6;
/// The smallest cell of a scatter matrix (px): a smaller (or NaN) size is raised to it.
const MIN_CELL_PX: f64 = 40.0;

/// Font size (px) of titles and of axis labels.
pub(crate) const TITLE_FONT: f64 = 15.0;
pub(crate) const LABEL_FONT: f64 = 13.0;
/// Font size (px) of legend entries.
pub(crate) const LEGEND_FONT: f64 = 12.0;

/// The ticks of a full-size plot.
pub(crate) const PLOT_TICKS: Ticks = Ticks {
    font: 11.0,
    count: 5.0,
};

/// A drawing area of the SVG: pixel box and data ranges.
pub(crate) struct Frame {
    pub(crate) left: f64,
    pub(crate) top: f64,
    pub(crate) width: f64,
    pub(crate) height: f64,
    pub(crate) xr: [f64; 2],
    pub(crate) yr: [f64; 2],
}

impl Frame {
    fn px(&self, p: [f64; 2]) -> (f64, f64) {
        // in halves where the span overflows (a frame may be as wide as f64 allows); halving
        // would lose a subnormal span
        let along = |v: f64, r: [f64; 2]| {
            let span = r[1] - r[0];
            if span.is_finite() {
                (v - r[0]) / span
            } else {
                (v * 0.5 - r[0] * 0.5) / (r[1] * 0.5 - r[0] * 0.5)
            }
        };
        (
            self.left + along(p[0], self.xr) * self.width,
            self.top + self.height - along(p[1], self.yr) * self.height,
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

    /// The title above the frame, centred on it but kept inside a document `width` px wide.
    pub(crate) fn title(&self, out: &mut String, title: &str, width: f64) {
        let half = 0.5 * text_width(title, TITLE_FONT);
        let centre =
            (self.left + 0.5 * self.width).clamp(half + 5.0, (width - half - 5.0).max(half + 5.0));
        let _ = writeln!(
            out,
            "<text x=\"{centre:.1}\" y=\"24\" font-size=\"{TITLE_FONT}\" text-anchor=\"middle\">{}</text>",
            escape(title)
        );
    }

    /// The axis labels: `x_label` under the frame (`height`: of the document), `y_label`
    /// turned left of it.
    pub(crate) fn labels(&self, out: &mut String, height: f64, x_label: &str, y_label: &str) {
        let _ = writeln!(
            out,
            "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{LABEL_FONT}\" text-anchor=\"middle\">{}</text>",
            self.left + 0.5 * self.width,
            height - 20.0,
            escape(x_label)
        );
        let _ = writeln!(
            out,
            "<text transform=\"translate(20 {:.1}) rotate(-90)\" font-size=\"{LABEL_FONT}\" text-anchor=\"middle\">{}</text>",
            self.top + 0.5 * self.height,
            escape(y_label)
        );
    }

    /// The frame's border and, with `ticks`, its tick marks and values.
    pub(crate) fn axes(&self, out: &mut String, ticks: Option<Ticks>) {
        let _ = writeln!(
            out,
            "<rect x=\"{:.2}\" y=\"{:.2}\" width=\"{:.2}\" height=\"{:.2}\" fill=\"none\" stroke=\"black\"/>",
            self.left, self.top, self.width, self.height
        );
        let Some(Ticks { font, count }) = ticks else {
            return;
        };
        let mark = 0.45 * font;
        for t in ticks_about(self.xr[0], self.xr[1], count) {
            let (x, y) = self.px([t, self.yr[0]]);
            let _ = writeln!(
                out,
                "<line x1=\"{x:.2}\" y1=\"{y:.2}\" x2=\"{x:.2}\" y2=\"{:.2}\" stroke=\"black\"/><text x=\"{x:.2}\" y=\"{:.2}\" font-size=\"{font}\" text-anchor=\"middle\">{}</text>",
                y + mark,
                y + mark + 1.2 * font,
                fmt_tick(t)
            );
        }
        for t in ticks_about(self.yr[0], self.yr[1], count) {
            let (x, y) = self.px([self.xr[0], t]);
            let _ = writeln!(
                out,
                "<line x1=\"{:.2}\" y1=\"{y:.2}\" x2=\"{x:.2}\" y2=\"{y:.2}\" stroke=\"black\"/><text x=\"{:.2}\" y=\"{:.2}\" font-size=\"{font}\" text-anchor=\"end\">{}</text>",
                x - mark,
                x - mark - 0.3 * font,
                y + 0.35 * font,
                fmt_tick(t)
            );
        }
    }

    /// Width (px) of the widest vertical-axis tick value of [`axes`](Self::axes).
    fn y_tick_width(&self, ticks: Ticks) -> f64 {
        ticks_about(self.yr[0], self.yr[1], ticks.count)
            .iter()
            .map(|&t| text_width(&fmt_tick(t), ticks.font))
            .fold(0.0, f64::max)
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
    /// The plot as an SVG document of at least `width` x `height` pixels, larger where the
    /// title, a label, a tick value or the legend would not fit; each series is a
    /// `<g class="series">` element.
    #[must_use]
    pub fn to_svg(&self, width: f64, height: f64) -> String {
        let xr = range(
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p[0])),
        );
        let yr = range(
            self.series
                .iter()
                .flat_map(|s| s.points.iter().map(|p| p[1])),
        );
        let legend = self
            .series
            .iter()
            .map(|s| 18.0 + text_width(&s.name, LEGEND_FONT))
            .fold(0.0, f64::max);
        let layout = Layout {
            title: &self.title,
            x_label: &self.x_label,
            y_label: &self.y_label,
            right: (20.0 + legend + 10.0).max(40.0),
            min_frame_height: 20.0 * self.series.len() as f64,
        };
        let (frame, width, height) = layout.fit(width, height, xr, yr);
        let mut out = header(width, height);
        frame.title(&mut out, &self.title, width);
        frame.axes(&mut out, Some(PLOT_TICKS));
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
                "<rect x=\"{lx:.1}\" y=\"{:.1}\" width=\"12\" height=\"12\" fill=\"{colour}\"/><text x=\"{:.1}\" y=\"{ly:.1}\" font-size=\"{LEGEND_FONT}\">{}</text>",
                ly - 10.0,
                lx + 18.0,
                escape(&s.name)
            );
        }
        out.push_str("</svg>\n");
        out
    }
}

/// What a plot with a frame, a title, axis labels and something at its right (a legend)
/// needs room for.
pub(crate) struct Layout<'a> {
    pub(crate) title: &'a str,
    pub(crate) x_label: &'a str,
    pub(crate) y_label: &'a str,
    /// Room (px) right of the frame.
    pub(crate) right: f64,
    /// Smallest frame height (px) the right-hand content needs.
    pub(crate) min_frame_height: f64,
}

impl Layout<'_> {
    /// The frame, and the document's width and height: at least `width` x `height`, larger
    /// where a text would not fit.
    pub(crate) fn fit(
        &self,
        width: f64,
        height: f64,
        xr: [f64; 2],
        yr: [f64; 2],
    ) -> (Frame, f64, f64) {
        let probe = Frame {
            left: 0.0,
            top: 0.0,
            width: 1.0,
            height: 1.0,
            xr,
            yr,
        };
        // the y label is turned at x = 20; the tick values end 8 px left of the frame
        let left = (36.0 + probe.y_tick_width(PLOT_TICKS) + 9.0).max(80.0);
        let x_label = text_width(self.x_label, LABEL_FONT);
        let min_frame_width = (x_label + 10.0 - 2.0 * left.min(self.right)).max(100.0);
        let width = width
            .max(left + min_frame_width + self.right)
            .max(text_width(self.title, TITLE_FONT) + 10.0)
            .min(MAX_DOCUMENT_PX);
        let min_frame_height = (text_width(self.y_label, LABEL_FONT) + 10.0)
            .max(self.min_frame_height)
            .max(100.0);
        let height = height.max(min_frame_height + 100.0).min(MAX_DOCUMENT_PX);
        let frame = Frame {
            left,
            top: 40.0,
            width: width - left - self.right,
            height: height - 100.0,
            xr,
            yr,
        };
        (frame, width, height)
    }
}

pub(crate) fn header(width: f64, height: f64) -> String {
    format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{width}\" height=\"{height}\" viewBox=\"0 0 {width} {height}\" font-family=\"sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
    )
}

/// The ticks of the panels of a scatter matrix.
const PANEL_TICKS: Ticks = Ticks {
    font: 8.0,
    count: 3.0,
};

/// A scatter matrix of `columns` (each a variable's samples, all the same length) named by
/// `names`, as in fig. 2.11: scatter plots above the diagonal, each with its axis values, the
/// Pearson correlation coefficients `correlation[i][j]` below it (`n/a` where one is not
/// defined, e.g. for a constant variable), and a histogram of each variable on the diagonal.
/// `cell` is the size of one cell (px, from 40 px: a smaller or NaN size is raised to it). Without a finite sample the matrix says that the set
/// is empty instead of drawing empty panels.
#[must_use]
pub fn scatter_matrix(
    names: &[&str],
    columns: &[Vec<f64>],
    correlation: &[Vec<f64>],
    cell: f64,
) -> String {
    let cell = if cell.is_nan() {
        MIN_CELL_PX
    } else {
        cell.clamp(MIN_CELL_PX, MAX_DOCUMENT_PX)
    };
    let n = columns.len().min(names.len());
    let margin = 30.0;
    let empty = !columns.iter().flatten().any(|v| v.is_finite());
    if n == 0 || empty {
        let message = "empty set: nothing to plot";
        let size = (margin + cell * n as f64 + 10.0).max(text_width(message, LEGEND_FONT) + 20.0);
        let mut out = header(size, size);
        let _ = writeln!(
            out,
            "<text class=\"empty\" x=\"{:.1}\" y=\"{:.1}\" font-size=\"{LEGEND_FONT}\" text-anchor=\"middle\">{message}</text>",
            0.5 * size,
            0.5 * size
        );
        out.push_str("</svg>\n");
        return out;
    }
    let size = margin + cell * n as f64 + 10.0;
    let mut out = header(size, size);
    let ranges: Vec<[f64; 2]> = columns.iter().map(|c| range(c.iter().copied())).collect();
    // room for the panels' tick values: left of and below each frame
    let (pad_left, pad_bottom) = (34.0, 14.0);
    for (i, &yr) in ranges.iter().enumerate().take(n) {
        for (j, &xr) in ranges.iter().enumerate().take(n) {
            let frame = Frame {
                left: margin + cell * j as f64 + pad_left,
                top: margin + cell * i as f64 + 3.0,
                width: cell - pad_left - 3.0,
                height: cell - pad_bottom - 3.0,
                xr,
                yr,
            };
            if i < j {
                frame.axes(&mut out, Some(PANEL_TICKS));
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
                frame.axes(&mut out, None);
                let c = correlation
                    .get(i)
                    .and_then(|r| r.get(j))
                    .copied()
                    .filter(|c| c.is_finite());
                let text = c.map_or_else(|| "n/a".to_owned(), |c| format!("{c:.3}"));
                let _ = writeln!(
                    out,
                    "<text class=\"correlation\" x=\"{:.1}\" y=\"{:.1}\" font-size=\"{:.0}\" text-anchor=\"middle\">{text}</text>",
                    frame.left + 0.5 * frame.width,
                    frame.top + 0.5 * frame.height + 5.0,
                    (cell / 6.0).clamp(8.0, 16.0)
                );
            } else {
                frame.axes(&mut out, None);
                histogram(&mut out, &frame, &columns[i]);
                let font = ((frame.width - 6.0)
                    / (CHAR_WIDTH_EM * names[i].chars().count().max(1) as f64))
                    .min(LEGEND_FONT);
                let _ = writeln!(
                    out,
                    "<text x=\"{:.1}\" y=\"{:.1}\" font-size=\"{font:.1}\" text-anchor=\"middle\">{}</text>",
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
            (Some(&a), Some(&b)) if b > a && (b - a).is_finite() => [a, b],
            _ => [0.0, 1.0],
        };
        let finite = (0..self.ys.len())
            .flat_map(|j| (0..self.xs.len()).map(move |i| (i, j)))
            .filter_map(|(i, j)| self.value(i, j));
        let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
        let layout = Layout {
            title: &self.title,
            x_label: &self.x_label,
            y_label: &self.y_label,
            right: Self::legend_label_offset([lo, hi]) + 0.2 * LEGEND_FONT + 10.0,
            min_frame_height: text_width(&self.value_label, LEGEND_FONT) + 10.0,
        };
        let (frame, width, height) = layout.fit(width, height, span(&xe), span(&ye));
        let scale = |v: f64| if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
        let mut out = header(width, height);
        frame.title(&mut out, &self.title, width);
        out.push_str("<g class=\"cells\">\n");
        for j in 0..self.ys.len() {
            for i in 0..self.xs.len() {
                let (x0, y1) = frame.px([xe[i], ye[j]]);
                let (x1, y0) = frame.px([xe[i + 1], ye[j + 1]]);
                let (w, h) = (x1 - x0, y1 - y0);
                if ![x0, x1, y0, y1, w, h].iter().all(|v| v.is_finite()) {
                    // a cell at a non-finite grid coordinate cannot be drawn
                    continue;
                }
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
        frame.axes(&mut out, Some(PLOT_TICKS));
        frame.labels(&mut out, height, &self.x_label, &self.y_label);
        self.legend(&mut out, &frame, [lo, hi]);
        out.push_str("</svg>\n");
        out
    }

    /// The rounded legend values of the colour bar for the value range `range`.
    fn legend_values(range: [f64; 2]) -> Option<[String; 2]> {
        (range[0].is_finite() && range[1].is_finite()).then(|| {
            range.map(|v| {
                // rounded to 4 decimals, unless that overflows (|v| near f64::MAX)
                let rounded = (v * 1e4).round() / 1e4;
                fmt_tick(if rounded.is_finite() { rounded } else { v })
            })
        })
    }

    /// Offset (px) from the right of the frame to the turned value label: past the colour bar
    /// and the widest of its values and of the word "infeasible".
    fn legend_label_offset(range: [f64; 2]) -> f64 {
        let values = Self::legend_values(range).map_or(0.0, |v| {
            v.iter()
                .map(|t| text_width(t, PLOT_TICKS.font))
                .fold(0.0, f64::max)
        });
        40.0 + values.max(text_width("infeasible", PLOT_TICKS.font)) + 14.0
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
        if let Some([low, high]) = Self::legend_values(range) {
            for (text, y) in [(high, frame.top + 10.0), (low, frame.top + frame.height)] {
                let _ = write!(
                    out,
                    "<text x=\"{:.1}\" y=\"{y:.1}\" font-size=\"11\">{text}</text>",
                    left + 20.0
                );
            }
        }
        let _ = writeln!(
            out,
            "<text transform=\"translate({:.1} {:.1}) rotate(-90)\" font-size=\"12\" text-anchor=\"middle\">{}</text><rect x=\"{left:.1}\" y=\"{:.1}\" width=\"16\" height=\"10\" fill=\"#d9d9d9\"/><text x=\"{:.1}\" y=\"{:.1}\" font-size=\"11\">infeasible</text></g>",
            frame.left + frame.width + Self::legend_label_offset(range),
            frame.top + 0.5 * frame.height,
            escape(&self.value_label),
            frame.top + frame.height + 20.0,
            left + 20.0,
            frame.top + frame.height + 29.0
        );
    }
}

/// The `<text>` elements of an SVG document that extend past its view box, each described
/// as `"<content>" at x..x, y..y`; empty when every text fits.
///
/// A text is taken as [`CHAR_WIDTH_EM`] of its font size wide per character (entities count as
/// one), from 0.8 of its font size above its baseline to 0.2 below, placed by its `x`, `y`,
/// `text-anchor` and a `translate(x y) rotate(-90)` transform, which are the forms this module
/// writes.
#[must_use]
pub fn overflowing_text(svg: &str) -> Vec<String> {
    let attribute = |tag: &str, name: &str| -> Option<String> {
        let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
        let end = tag[start..].find('"')? + start;
        Some(tag[start..end].to_owned())
    };
    let number = |tag: &str, name: &str| attribute(tag, name).and_then(|v| v.parse::<f64>().ok());
    let Some(view) = svg
        .find("<svg")
        .and_then(|start| attribute(&svg[start..], "viewBox"))
        .map(|v| {
            v.split_whitespace()
                .filter_map(|c| c.parse::<f64>().ok())
                .collect::<Vec<_>>()
        })
        .filter(|v| v.len() == 4)
    else {
        return vec!["no viewBox".to_owned()];
    };
    let (x_max, y_max) = (view[0] + view[2], view[1] + view[3]);
    let mut out = Vec::new();
    let mut rest = svg;
    while let Some(start) = rest.find("<text") {
        let after = &rest[start..];
        let Some(tag_end) = after.find('>') else {
            break;
        };
        let tag = &after[..tag_end];
        let body_end = after.find("</text>").unwrap_or(after.len());
        let body = &after[(tag_end + 1).min(body_end)..body_end];
        rest = &after[body_end.min(after.len())..];
        let content: String = {
            let mut text = String::new();
            let mut chars = body.chars();
            while let Some(c) = chars.next() {
                if c == '&' {
                    chars.by_ref().find(|&c| c == ';');
                    text.push('?');
                } else {
                    text.push(c);
                }
            }
            text
        };
        let font = number(tag, "font-size").unwrap_or(16.0);
        let width = text_width(&content, font);
        let shift = match attribute(tag, "text-anchor").as_deref() {
            Some("middle") => -0.5 * width,
            Some("end") => -width,
            _ => 0.0,
        };
        let (along, across) = ([shift, shift + width], [-0.8 * font, 0.2 * font]);
        let (xs, ys) = match attribute(tag, "transform") {
            Some(transform) if transform.contains("rotate(-90)") => {
                let coords: Vec<f64> = transform
                    .trim_start_matches("translate(")
                    .split([' ', ')', ','])
                    .filter_map(|c| c.parse().ok())
                    .collect();
                let (tx, ty) = (
                    coords.first().copied().unwrap_or(0.0),
                    coords.get(1).copied().unwrap_or(0.0),
                );
                // turned a quarter to the left: along the text is up the page
                (
                    [tx + across[0], tx + across[1]],
                    [ty - along[1], ty - along[0]],
                )
            }
            _ => {
                let (x, y) = (
                    number(tag, "x").unwrap_or(0.0),
                    number(tag, "y").unwrap_or(0.0),
                );
                ([x + along[0], x + along[1]], [y + across[0], y + across[1]])
            }
        };
        let tolerance = 0.5;
        if xs[0] < view[0] - tolerance
            || xs[1] > x_max + tolerance
            || ys[0] < view[1] - tolerance
            || ys[1] > y_max + tolerance
        {
            out.push(format!(
                "\"{content}\" at x {:.1}..{:.1}, y {:.1}..{:.1} (view box {} x {})",
                xs[0], xs[1], ys[0], ys[1], view[2], view[3]
            ));
        }
    }
    out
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
        let t = ticks_about(0.13, 1.72, 5.0);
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

    #[test]
    fn overflow_check_finds_text_past_the_view_box() {
        let fits = format!(
            "{}<text x=\"50\" y=\"20\" font-size=\"10\">abc</text></svg>",
            header(100.0, 40.0)
        );
        assert!(overflowing_text(&fits).is_empty());
        let right = format!(
            "{}<text x=\"90\" y=\"20\" font-size=\"10\">abcdef</text></svg>",
            header(100.0, 40.0)
        );
        assert_eq!(overflowing_text(&right).len(), 1);
        let middle = format!(
            "{}<text x=\"10\" y=\"20\" font-size=\"10\" text-anchor=\"middle\">abcdef</text></svg>",
            header(100.0, 40.0)
        );
        assert_eq!(overflowing_text(&middle).len(), 1);
        let turned = format!(
            "{}<text transform=\"translate(20 20) rotate(-90)\" font-size=\"10\" text-anchor=\"middle\">abcdefgh</text></svg>",
            header(100.0, 40.0)
        );
        assert_eq!(
            overflowing_text(&turned).len(),
            1,
            "48 px of text turned in a 40 px box"
        );
    }

    #[test]
    fn long_legends_titles_and_labels_fit() {
        let series = |name: &str| Series {
            name: name.to_owned(),
            points: vec![[0.0, 1.0], [1.0, 1e-4]],
            style: Style::Markers,
        };
        let plot = Plot {
            title: "A title much longer than the plot is wide, as a figure caption can be".into(),
            x_label: "a very long horizontal axis label with its unit in brackets (m^2 s^-1)"
                .into(),
            y_label: "an equally long vertical axis label, which must fit the frame's height"
                .into(),
            series: vec![
                series("Table 2.4 (thesis values)"),
                series("Table 2.4 under our regular-workspace model"),
            ],
        };
        let svg = plot.to_svg(400.0, 200.0);
        assert!(
            overflowing_text(&svg).is_empty(),
            "{:?}",
            overflowing_text(&svg)
        );
        assert!(svg.contains(">Table 2.4 under our regular-workspace model<"));
    }

    #[test]
    fn every_scatter_panel_has_axis_values_and_undefined_correlations_say_so() {
        let cols = vec![
            vec![1.0, 2.0, 3.0],
            vec![2.0, 2.0, 2.0],
            vec![0.1, 0.3, 0.2],
        ];
        let corr = vec![
            vec![1.0, f64::NAN, 0.5],
            vec![f64::NAN, f64::NAN, f64::NAN],
            vec![0.5, f64::NAN, 1.0],
        ];
        let svg = scatter_matrix(&["first variable", "b", "c"], &cols, &corr, 110.0);
        assert!(!svg.contains("NaN"), "{svg}");
        assert_eq!(count(&svg, ">n/a<"), 2);
        // three panels above the diagonal, each with at least two values per axis
        let values = count(&svg, "font-size=\"8\"");
        assert!(values >= 3 * 4, "{values} tick values");
        assert!(
            overflowing_text(&svg).is_empty(),
            "{:?}",
            overflowing_text(&svg)
        );
    }

    #[test]
    fn an_empty_scatter_matrix_says_the_set_is_empty() {
        let svg = scatter_matrix(&["a", "b"], &[vec![], vec![]], &[], 110.0);
        assert!(svg.contains("empty set") && !svg.contains("NaN"));
        assert_eq!(count(&svg, "<g class=\"series\""), 0);
        assert!(overflowing_text(&svg).is_empty());
    }
}
