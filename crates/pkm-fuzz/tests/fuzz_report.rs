//! Fuzz of pkm-report: plots, heat maps and scatter matrices of adversarial data and sizes,
//! tables, relative differences and report file names. Each call: no panic, no hang, and no
//! `NaN` or `inf` written into an SVG document (a non-finite datum is left out or shown as
//! `n/a`).

use pkm_fuzz::strategies::{float, floats, positive};
use pkm_fuzz::{check, check_value, config};
use pkm_report::svg::{HeatMap, Plot, Series, Style, scatter_matrix};
use pkm_report::{Report, markdown_table, relative_difference};
use proptest::prelude::*;

/// An SVG document whose `Debug` form is its text without quotes, so that the harness
/// searches the numbers it writes, attributes included (its labels in these tests hold no
/// `NaN` or `inf` of their own).
struct Svg(String);

impl std::fmt::Debug for Svg {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.replace('"', " "))
    }
}

fn points() -> impl Strategy<Value = Vec<[f64; 2]>> {
    prop::collection::vec([float(), float()], 0..12)
}

fn style() -> impl Strategy<Value = Style> {
    prop::sample::select(vec![Style::Markers, Style::Line, Style::Highlight])
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn plots(
        series in prop::collection::vec((points(), style()), 0..4),
        size in [positive(), positive()],
    ) {
        let plot = Plot {
            title: "fuzz".into(),
            x_label: "x [m]".into(),
            y_label: "y [m]".into(),
            series: series
                .iter()
                .enumerate()
                .map(|(k, (points, style))| Series { name: format!("s{k}"), points: points.clone(), style: *style })
                .collect(),
        };
        let input = (series, size);
        check_value("Plot::to_svg", &input, move || Svg(plot.to_svg(size[0] * 100.0, size[1] * 100.0)))?;
    }

    #[test]
    fn heat_maps_and_scatter_matrices(
        xs in floats(float(), 6),
        ys in floats(float(), 6),
        values in prop::collection::vec(prop::collection::vec(prop::option::of(float()), 0..6), 0..6),
        columns in prop::collection::vec(floats(float(), 8), 0..4),
        correlation in prop::collection::vec(floats(float(), 4), 0..4),
        cell in positive(),
    ) {
        let map = HeatMap {
            title: "fuzz".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            value_label: "E [J]".into(),
            xs: xs.clone(),
            ys: ys.clone(),
            values: values.clone(),
        };
        check_value("HeatMap::to_svg", &(&xs, &ys, &values), move || Svg(map.to_svg(640.0, 480.0)))?;
        let input = (columns.clone(), correlation.clone(), cell);
        check_value("scatter_matrix", &input, move || {
            Svg(scatter_matrix(&["a", "b", "c", "d"], &columns, &correlation, cell * 50.0))
        })?;
    }

    #[test]
    fn tables_differences_and_names(
        ours in float(),
        thesis in float(),
        cells in prop::collection::vec(prop::collection::vec("[ -~]{0,6}", 0..4), 0..4),
        names in prop::collection::vec("[./a-z]{0,6}", 0..4),
    ) {
        check_value("relative_difference", &(ours, thesis), move || Svg(relative_difference(ours, thesis)))?;
        let c = cells.clone();
        check_value("markdown_table", &cells, move || markdown_table(&["a", "b"], &c))?;
        let n = names.clone();
        check("Report::add_file", &names, move || {
            let mut report = Report::new();
            for name in n {
                report.add_file(name, "x")?;
            }
            Ok::<_, pkm_report::ReportError>(report.files.len())
        })?;
    }
}
