//! End-to-end tests of the `pkm` binary: every example configuration runs and writes the files
//! it announces; every malformed file fails with a message naming the file, the field and the
//! value, and leaves no output folder; `pkm reproduce` writes SVG figures that contain the
//! plotted data (the checks of issue 10); `pkm analyze` analyses every shipped mechanism
//! description consistently (issue 14).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The workspace root (the example configurations live in `examples/configs/`).
fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A fresh, absent folder in the temporary directory.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("pkm-cli-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn pkm(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_pkm"))
        .args(args)
        .current_dir(root())
        .output()
        .unwrap()
}

/// The `.toml` files of `dir`, sorted.
fn tomls(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// The subcommand of a configuration: its file stem up to the first `_`.
fn subcommand(file: &Path) -> String {
    let stem = file.file_stem().unwrap().to_string_lossy().into_owned();
    stem.split('_').next().unwrap().to_owned()
}

#[test]
fn every_example_configuration_runs() {
    let files = tomls(&root().join("examples/configs"));
    let commands: Vec<String> = files.iter().map(|f| subcommand(f)).collect();
    for c in ["analyze", "design", "motors", "place", "trajectory"] {
        assert!(commands.iter().any(|x| x == c), "no example for `pkm {c}`");
    }
    for (file, command) in files.iter().zip(&commands) {
        let out = scratch(&format!("example-{command}"));
        // the settings of `pkm analyze` go with a description file
        let rrr3 = root().join("examples/mechanisms/rrr3.toml");
        let input = if command == "analyze" {
            vec![rrr3.to_str().unwrap(), "--config", file.to_str().unwrap()]
        } else {
            vec![file.to_str().unwrap()]
        };
        let mut args = vec![command.as_str()];
        args.extend(&input);
        args.extend(["--out", out.to_str().unwrap(), "--json", "--threads", "2"]);
        let output = pkm(&args);
        assert!(
            output.status.success(),
            "{}: {}",
            file.display(),
            String::from_utf8_lossy(&output.stderr)
        );
        let summary: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        assert_eq!(summary["command"], command.as_str());
        if command == "place" {
            // the study's part beyond the thesis is in the summary
            let beyond = &summary["summary"]["beyond_the_thesis"];
            assert!(beyond["five_axis_reference_energy_j"].as_f64().unwrap() > 0.0);
            for key in ["energy_optimum", "stiffness_optimum"] {
                let best = &beyond[key];
                assert!(best.is_null() || best["min_stiffness_n_per_m"].as_f64().unwrap() > 0.0);
            }
        }
        assert!(out.join("report.md").is_file());
        let listed = summary["files"].as_array().unwrap();
        assert!(!listed.is_empty(), "{}", file.display());
        for f in listed {
            assert!(out.join(f.as_str().unwrap()).is_file(), "{f} missing");
        }
        // the output folder is now full: a second run is refused and changes nothing
        let mut args = vec![command.as_str()];
        args.extend(&input);
        args.extend(["--out", out.to_str().unwrap()]);
        let again = pkm(&args);
        assert!(!again.status.success());
        assert!(String::from_utf8_lossy(&again.stderr).contains("not empty"));
        assert_eq!(
            std::fs::read_dir(&out).unwrap().count(),
            count_top_level(listed) + 1
        );
        std::fs::remove_dir_all(&out).unwrap();
    }
}

/// Number of distinct top-level entries of the listed files.
fn count_top_level(listed: &[serde_json::Value]) -> usize {
    let mut top: Vec<&str> = listed
        .iter()
        .map(|f| f.as_str().unwrap().split('/').next().unwrap())
        .collect();
    top.sort_unstable();
    top.dedup();
    top.len()
}

/// The `# expect-<key>: value` line of a fixture.
fn expectation(text: &str, key: &str) -> String {
    let prefix = format!("# expect-{key}: ");
    text.lines()
        .find_map(|l| l.strip_prefix(&prefix))
        .unwrap_or_else(|| panic!("fixture without `{prefix}`"))
        .to_owned()
}

#[test]
fn malformed_files_fail_naming_file_field_and_value() {
    let fixtures = tomls(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures"));
    assert!(fixtures.len() >= 4);
    for file in &fixtures {
        let text = std::fs::read_to_string(file).unwrap();
        let (field, value) = (expectation(&text, "field"), expectation(&text, "value"));
        let out = scratch("malformed");
        let output = pkm(&[
            &subcommand(file),
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{}", file.display());
        assert!(
            stderr.contains(&file.display().to_string()),
            "{}: {stderr}",
            file.display()
        );
        assert!(
            stderr.contains(&format!("field `{field}` = {value}:")),
            "{}: {stderr}",
            file.display()
        );
        assert!(
            !out.exists() || std::fs::read_dir(&out).unwrap().next().is_none(),
            "{}: partial output",
            file.display()
        );
    }
}

/// Every `<g class="series">` group of an SVG document with the number of points it draws
/// (markers, or vertices of its polyline).
fn series_points(svg: &str) -> Vec<usize> {
    svg.split("<g class=\"series\"")
        .skip(1)
        .map(|group| {
            let group = &group[..group.find("</g>").unwrap()];
            let markers = group.matches("<circle").count();
            let vertices = group
                .split("points=\"")
                .skip(1)
                .map(|p| p[..p.find('"').unwrap()].split_whitespace().count())
                .sum::<usize>();
            markers + vertices
        })
        .collect()
}

fn svg_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            svg_files(&p, out);
        } else if p.extension().is_some_and(|x| x == "svg") {
            out.push(p);
        }
    }
}

#[test]
fn reproduce_writes_figures_with_the_plotted_data() {
    let out = scratch("reproduce");
    // `--budget tiny` (hidden): the smallest budgets, so that the test stays fast
    let output = pkm(&[
        "reproduce",
        "--budget",
        "tiny",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    for chapter in ["chapter2/", "chapter3/", "chapter4/"] {
        assert!(report.contains(chapter), "{chapter}");
    }
    // every linked file exists
    for link in report.split("](").skip(1) {
        let target = &link[..link.find(')').unwrap()];
        if !target.contains("://") {
            assert!(out.join(target).is_file(), "broken link {target}");
        }
    }
    let mut svgs = Vec::new();
    svg_files(&out, &mut svgs);
    assert!(svgs.len() >= 8, "{svgs:?}");
    for svg in &svgs {
        let text = std::fs::read_to_string(svg).unwrap();
        // no legend, label, title or tick value is cut off at the edge of the figure
        let overflowing = pkm_report::svg::overflowing_text(&text);
        assert!(
            overflowing.is_empty(),
            "{}: {overflowing:#?}",
            svg.display()
        );
        assert!(!text.contains(">NaN<"), "{}: a NaN is shown", svg.display());
        let series = series_points(&text);
        // a heat map's cells, a mechanism drawing's joints
        let cells =
            text.matches("<rect class=\"cell").count() + text.matches("<g class=\"joint\"").count();
        assert!(
            !series.is_empty() || cells > 0,
            "{}: no plotted data",
            svg.display()
        );
        assert!(
            series.iter().any(|&n| n > 0) || cells > 0,
            "{}: empty series",
            svg.display()
        );
    }
    // the Table 3.15 figure: ours and the thesis for each of M1-M4, one point per radius
    let fig = std::fs::read_to_string(out.join("chapter3/ch3_fig_force_table_3_15.svg")).unwrap();
    assert_eq!(series_points(&fig), vec![4; 8]);
    std::fs::remove_dir_all(&out).unwrap();
}

#[test]
fn a_bad_output_folder_is_refused_before_the_computation() {
    let base = scratch("out-checks");
    std::fs::create_dir_all(&base).unwrap();
    let design = root().join("examples/configs/design.toml");
    let design = design.to_str().unwrap();
    // a non-empty folder: refused at once (the design study itself takes seconds)
    let full = base.join("full");
    std::fs::create_dir_all(&full).unwrap();
    std::fs::write(full.join("keep.txt"), "mine").unwrap();
    let started = std::time::Instant::now();
    let output = pkm(&["design", design, "--out", full.to_str().unwrap()]);
    assert!(!output.status.success());
    assert!(
        started.elapsed().as_secs_f64() < 1.0,
        "{:?}",
        started.elapsed()
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(stderr.contains("not empty"), "{stderr}");
    assert_eq!(
        std::fs::read_to_string(full.join("keep.txt")).unwrap(),
        "mine"
    );
    // a folder under a regular file: the file is named as the cause
    let file = base.join("plain.txt");
    std::fs::write(&file, "x").unwrap();
    let output = pkm(&[
        "design",
        design,
        "--out",
        file.join("out").to_str().unwrap(),
    ]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("plain.txt is a file, not a folder"),
        "{stderr}"
    );
    // the leftover of a run killed while writing is removed by the next run
    let stale = base.join(".next.partial-4294967295");
    std::fs::create_dir_all(&stale).unwrap();
    let output = pkm(&[
        "motors",
        root()
            .join("examples/configs/motors.toml")
            .to_str()
            .unwrap(),
        "--out",
        base.join("next").to_str().unwrap(),
    ]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    assert!(!stale.exists());
    assert!(String::from_utf8_lossy(&output.stderr).contains("removed"));
    std::fs::remove_dir_all(&base).unwrap();
}

#[cfg(unix)]
#[test]
fn a_device_or_huge_file_is_not_read_to_the_end() {
    let out = scratch("dev-zero");
    let output = pkm(&["design", "/dev/zero", "--out", out.to_str().unwrap()]);
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("/dev/zero") && stderr.contains("not a study file"),
        "{stderr}"
    );
    assert!(!out.exists());
}

/// The rows of a CSV file (header skipped), each field parsed (`None` when empty).
fn csv_rows(path: &Path) -> Vec<Vec<Option<f64>>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|f| f.parse().ok()).collect())
        .collect()
}

fn number(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap_or_else(|| panic!("not a number: {v}"))
}

/// Every number of `v` is finite (JSON has no NaN: a non-finite value would be `null`);
/// `null` is allowed only under the keys in `nullable`.
fn assert_finite(v: &serde_json::Value, key: &str, nullable: &[&str]) {
    match v {
        serde_json::Value::Null => assert!(nullable.contains(&key), "`{key}` is null"),
        serde_json::Value::Number(n) => assert!(n.as_f64().unwrap().is_finite(), "{key}"),
        serde_json::Value::Array(items) => {
            for item in items {
                assert_finite(item, key, nullable);
            }
        }
        serde_json::Value::Object(map) => {
            for (k, item) in map {
                assert_finite(item, k, nullable);
            }
        }
        _ => {}
    }
}

#[test]
fn every_mechanism_description_is_analysed_consistently() {
    let files = tomls(&root().join("examples/mechanisms"));
    assert!(files.len() >= 8, "{files:?}");
    for file in &files {
        let name = file.display().to_string();
        let out = scratch(&format!(
            "analyze-{}",
            file.file_stem().unwrap().to_string_lossy()
        ));
        let output = pkm(&[
            "analyze",
            &name,
            "--out",
            out.to_str().unwrap(),
            "--json",
            "--threads",
            "2",
            "--resolution",
            "5",
            "--section-resolution",
            "7",
        ]);
        assert!(
            output.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&output.stderr)
        );
        let summary: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
        assert_eq!(summary["command"], "analyze");
        let s = &summary["summary"];
        // passive joints have no limits; a region that fails at home has no radius
        assert_finite(s, "summary", &["limits", "radius", "inverse_condition"]);
        let report = std::fs::read_to_string(out.join("report.md")).unwrap();
        for section in [
            "## Reachable workspace",
            "## Regular workspace",
            "## 1/kappa and singularity proximity over sections",
            "## Joint ranges",
            "## Assembly modes at home",
        ] {
            assert!(report.contains(section), "{name}: no {section}");
        }
        for link in report.split("](").skip(1) {
            let target = &link[..link.find(')').unwrap()];
            assert!(out.join(target).is_file(), "{name}: broken link {target}");
        }
        // the mechanism drawn at home: every joint of every leg, in each view
        let drawing = std::fs::read_to_string(out.join("mechanism.svg")).unwrap();
        let joints = pkm_report::drawing::read_joints(&drawing);
        let views = if drawing.contains("data-view=\"isometric\"") {
            4
        } else {
            1
        };
        assert!(
            !joints.is_empty() && joints.len() % views == 0,
            "{name}: {} joints",
            joints.len()
        );
        assert!(
            joints.iter().any(|j| j.actuated),
            "{name}: no actuated joint drawn"
        );
        for f in summary["files"].as_array().unwrap() {
            let path = out.join(f.as_str().unwrap());
            if path.extension().is_some_and(|e| e == "svg") {
                let text = std::fs::read_to_string(&path).unwrap();
                assert!(
                    pkm_report::svg::overflowing_text(&text).is_empty(),
                    "{path:?}"
                );
                assert!(!text.contains("NaN"), "{path:?}");
            }
        }
        // 1/kappa and the singularity distances are in [0, 1] at home and in every cell
        let home_ci = number(&s["home"]["inverse_condition"]);
        assert!((0.0..=1.0).contains(&home_ci), "{name}: {home_ci}");
        let n = s["coordinates"].as_array().unwrap().len();
        let mut section_cells = 0;
        for f in summary["files"].as_array().unwrap() {
            let f = f.as_str().unwrap();
            if f.starts_with("section_") {
                for row in csv_rows(&out.join(f)) {
                    for v in row[2 * n..].iter().flatten() {
                        assert!((0.0..=1.0).contains(v), "{name} {f}: {v}");
                        section_cells += 1;
                    }
                }
            }
        }
        assert!(section_cells > 0, "{name}: no reachable section cell");
        // the regular workspace is inside the reachable one: every grid pose in the region
        // is among the reachable poses, with 1/kappa at least the threshold
        let names: Vec<&str> = s["coordinates"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_str().unwrap())
            .collect();
        let reach = &s["reachable"];
        let axes: Vec<usize> = reach["axes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| {
                names
                    .iter()
                    .position(|x| *x == a.as_str().unwrap())
                    .unwrap()
            })
            .collect();
        let (half, step) = (number(&reach["half_width"]), number(&reach["step"]));
        let home: Vec<f64> = s["home"]["pose"]
            .as_array()
            .unwrap()
            .iter()
            .map(number)
            .collect();
        let regular = &s["regular"];
        let min_ci = number(&regular["min_inverse_condition"]);
        let shape = regular["shape"].as_str().unwrap();
        let shape_dim = if matches!(shape, "disc" | "square") {
            2
        } else {
            3
        };
        let reachable = csv_rows(&out.join("reachable.csv"));
        assert_eq!(
            reachable.len() as u64,
            reach["reachable_poses"].as_u64().unwrap(),
            "{name}"
        );
        let mut checked = 0;
        if let Some(r) = regular["radius"].as_f64() {
            assert!(r <= half + 1e-12, "{name}: {r} > {half}");
            let per_axis = (2.0 * half / step).round() as usize + 1;
            let centre = &home;
            let grid = axes.iter().fold(vec![home.clone()], |poses, &j| {
                poses
                    .iter()
                    .flat_map(|p| {
                        (0..per_axis).map(move |k| {
                            let mut p = p.clone();
                            p[j] = centre[j] - half + k as f64 * step;
                            p
                        })
                    })
                    .collect()
            });
            for p in grid {
                let offsets: Vec<f64> = axes.iter().map(|&j| p[j] - home[j]).collect();
                let (inside, outside) = offsets.split_at(shape_dim.min(axes.len()));
                let within = match shape {
                    "disc" | "sphere" => inside.iter().map(|d| d * d).sum::<f64>().sqrt(),
                    _ => inside.iter().fold(0.0_f64, |m, d| m.max(d.abs())),
                } <= r + 1e-9;
                if !within || outside.iter().any(|d| d.abs() > 1e-9) {
                    continue;
                }
                let row = reachable
                    .iter()
                    .find(|row| (0..n).all(|j| (row[j].unwrap() - p[j]).abs() < 1e-9))
                    .unwrap_or_else(|| {
                        panic!("{name}: {p:?} in the regular workspace, not reachable")
                    });
                assert!(row[2 * n].unwrap() >= min_ci - 1e-12, "{name}: {row:?}");
                checked += 1;
            }
            assert!(checked >= 1, "{name}");
        }
        // forward kinematics at home's joints finds home; actuated ranges are within limits
        let modes = s["assembly_modes"].as_array().unwrap();
        assert!(
            modes.iter().any(|m| number(&m["distance_to_home"]) < 1e-6),
            "{name}: home is not among the assembly modes"
        );
        for m in modes {
            assert!(
                (0.0..=1.0).contains(&number(&m["inverse_condition"])),
                "{name}"
            );
        }
        for g in s["joint_ranges"].as_array().unwrap() {
            if let Some(limits) = g["limits"].as_array() {
                // a one-sided limit has a null (infinite) side
                let lo = limits[0].as_f64().unwrap_or(f64::NEG_INFINITY);
                let hi = limits[1].as_f64().unwrap_or(f64::INFINITY);
                assert!(number(&g["min"]) >= lo - 1e-12, "{name}: {g}");
                assert!(number(&g["max"]) <= hi + 1e-12, "{name}: {g}");
            }
        }
        std::fs::remove_dir_all(&out).unwrap();
    }
}

#[test]
fn analyze_settings_and_descriptions_are_checked() {
    let rrr3 = root().join("examples/mechanisms/rrr3.toml");
    let rrr3 = rrr3.to_str().unwrap();
    let out = scratch("analyze-bad");
    let refused = |args: &[&str], expected: &[&str]| {
        let mut all = vec!["analyze"];
        all.extend(args);
        all.extend(["--out", out.to_str().unwrap()]);
        let output = pkm(&all);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{args:?}");
        for e in expected {
            assert!(stderr.contains(e), "{args:?}: `{e}` not in {stderr}");
        }
        assert!(!out.exists() || std::fs::read_dir(&out).unwrap().next().is_none());
    };
    // settings files: the file, the field and the value
    let fixtures = tomls(&Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/analyze"));
    assert!(fixtures.len() >= 5);
    for file in &fixtures {
        let text = std::fs::read_to_string(file).unwrap();
        let (field, value) = (expectation(&text, "field"), expectation(&text, "value"));
        let name = file.display().to_string();
        refused(
            &[rrr3, "--config", &name],
            &[&name, &format!("field `{field}` = {value}:")],
        );
    }
    // flags: the flag and the value
    refused(
        &[rrr3, "--resolution", "4"],
        &["--resolution 4: must be odd"],
    );
    refused(&[rrr3, "--resolution", "99"], &["--resolution 99:"]);
    refused(
        &[rrr3, "--min-inverse-condition", "0"],
        &["--min-inverse-condition 0:"],
    );
    refused(&[rrr3, "--shape", "sphere"], &["--shape sphere:"]);
    refused(
        &[rrr3, "--mode", "9"],
        &["--mode 9: the mechanism has the working modes 0..8"],
    );
    // a malformed or invalid description: the file (and the leg, joint and field)
    let dir = scratch("analyze-descriptions");
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(rrr3).unwrap();
    let cases = [
        (
            "syntax.toml",
            text.replace("[operational]", "[operational"),
            vec!["line"],
        ),
        (
            "formula.toml",
            text.replace("\"l1\", 0, 0", "\"l3\", 0, 0"),
            vec!["leg 0", "joint 0", "l3"],
        ),
        (
            "unknown_field.toml",
            text.replace("search_radius", "search_radios"),
            vec!["search_radios"],
        ),
    ];
    for (file, contents, expected) in cases {
        let path = dir.join(file);
        std::fs::write(&path, contents).unwrap();
        let path = path.display().to_string();
        let mut expected: Vec<&str> = expected;
        expected.push(&path);
        refused(&[&path], &expected);
    }
    #[cfg(unix)]
    refused(&["/dev/zero"], &["/dev/zero", "larger than"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn sizes_beyond_the_resource_limits_are_refused_before_the_computation() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/budget");
    for file in tomls(&dir) {
        let out = scratch("budget");
        let start = std::time::Instant::now();
        let output = pkm(&[
            &subcommand(&file),
            file.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(
            output.status.code(),
            Some(1),
            "{}: {stderr}",
            file.display()
        );
        assert!(
            stderr.contains("needed, more than the limit") && stderr.contains("--limits"),
            "{}: {stderr}",
            file.display()
        );
        assert!(start.elapsed().as_secs() < 60, "{}", file.display());
        assert!(!out.exists());
    }
    // the flag reaches the optimizer's budget: its limit scales with the factor
    let huge =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/budget/design_huge_population.toml");
    let output = pkm(&["--limits", "3", "design", huge.to_str().unwrap()]);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(1), "{stderr}");
    assert!(
        stderr.contains("evaluations: 1.000e10 needed, more than the limit of 3000000000"),
        "{stderr}"
    );
    // the flag takes a positive factor
    for bad in ["0", "-2", "nan", "x"] {
        let output = pkm(&["--limits", bad, "design", "examples/configs/design.toml"]);
        assert_eq!(output.status.code(), Some(2), "--limits {bad}");
    }
    let help = String::from_utf8_lossy(&pkm(&["--help"]).stdout).into_owned();
    assert!(help.contains("--limits <FACTOR>"), "{help}");
}

/// `pkm evaluate ARGS` with `input` on standard input: (status, output lines as JSON, stderr).
fn evaluate(args: &[&str], input: &str) -> (bool, Vec<serde_json::Value>, String) {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_pkm"))
        .arg("evaluate")
        .args(args)
        .current_dir(root())
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // a command that refuses its arguments exits without reading its input: the pipe may
    // then be closed before everything is written
    match child.stdin.take().unwrap().write_all(input.as_bytes()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => {}
        other => other.unwrap(),
    }
    let out = child.wait_with_output().unwrap();
    let lines = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    (
        out.status.success(),
        lines,
        String::from_utf8(out.stderr).unwrap(),
    )
}

const REQUESTS: &str = r#"{"kind": "prr3_design", "x": [1.412, 0.319, 0.620, 0.026, 0.023], "id": "design I"}
{"kind": "orthoglide_placement", "x": [0.0, 0.0, 0.0, 0.3], "id": 7}

{"kind": "orthoglide_placement", "x": [0.5, 0.5, 0.5, 0.0]}
{"kind": "prr3_design", "x": [2.0, 0.2, 0.3, 0.01, 0.01]}
"#;

#[test]
fn evaluate_answers_each_json_line_as_the_library_does() {
    use pkm::design::{Prr3Study, Prr3StudyParams, Synthesis};
    use pkm::pathplace::Placement;
    use pkm::pathplace::orthoglide::{FEED_RATE, orthoglide_3axis_rectangle};
    let (ok, lines, stderr) = evaluate(&[], REQUESTS);
    assert!(ok, "{stderr}");
    assert_eq!(lines.len(), 4, "the blank line is skipped");
    let study = Synthesis::new(Prr3Study::new(Prr3StudyParams::default()).unwrap());
    let design_i = study.assess(&[1.412, 0.319, 0.620, 0.026, 0.023]);
    assert_eq!(lines[0]["id"], "design I");
    assert_eq!(lines[0]["line"], 1);
    assert_eq!(
        lines[0]["objectives"],
        serde_json::json!(design_i.objectives)
    );
    assert_eq!(
        lines[0]["constraints"],
        serde_json::json!(design_i.constraints)
    );
    assert_eq!(lines[0]["feasible"], true);
    // Table 2.4, design I: m_t = 44.5 kg
    assert!((lines[0]["objectives"][0].as_f64().unwrap() - 44.5).abs() < 0.5);
    let problem = orthoglide_3axis_rectangle(0.03, 0.06, FEED_RATE).unwrap();
    let placed = problem.evaluate_free(&[0.0, 0.0, 0.0, 0.3]).unwrap();
    assert_eq!(lines[1]["id"], 7);
    assert_eq!(
        lines[1]["objectives"],
        serde_json::json!(placed.objectives(problem.regeneration()))
    );
    assert_eq!(lines[1]["ok"], true);
    let unreachable = problem.evaluate_free(&[0.5, 0.5, 0.5, 0.0]).unwrap_err();
    assert_eq!(lines[2]["line"], 4);
    assert_eq!(lines[2]["ok"], false);
    assert_eq!(lines[2]["error"], unreachable.to_string());
    assert_eq!(lines[3]["feasible"], false);
    assert!(
        lines[3]["infeasibility"]
            .as_str()
            .unwrap()
            .contains("assembly condition")
    );
}

#[test]
fn evaluate_shards_partition_the_input() {
    let (_, all, _) = evaluate(&[], REQUESTS);
    let (ok0, shard0, _) = evaluate(&["--shard", "0/2"], REQUESTS);
    let (ok1, shard1, _) = evaluate(&["--shard", "1/2"], REQUESTS);
    assert!(ok0 && ok1);
    let mut merged: Vec<_> = shard0.into_iter().chain(shard1).collect();
    merged.sort_by_key(|v| v["line"].as_u64());
    assert_eq!(merged, all);
    let (ok, _, stderr) = evaluate(&["--shard", "2/2"], REQUESTS);
    assert!(!ok && stderr.contains("0 <= K < N"), "{stderr}");
}

#[test]
fn evaluate_reports_malformed_lines_and_fails_after_writing_all() {
    let input = "{\"kind\": \"prr3_design\", \"x\": [1.0, 0.3, 0.6, 0.02, 0.02]}\nnot json\n{\"kind\": \"rocket\", \"x\": []}\n";
    let (ok, lines, stderr) = evaluate(&[], input);
    assert!(!ok);
    assert_eq!(lines.len(), 3);
    assert!(lines[0]["objectives"].is_array());
    assert!(lines[1]["error"].as_str().unwrap().starts_with("line 2:"));
    assert!(lines[2]["error"].as_str().unwrap().contains("rocket"));
    assert!(
        stderr.contains("2 of 3 lines are not valid requests"),
        "{stderr}"
    );
    let (ok, _, stderr) = evaluate(&["--input", "no/such/file.jsonl"], "");
    assert!(!ok && stderr.contains("no/such/file.jsonl"), "{stderr}");
}
