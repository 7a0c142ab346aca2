//! `runway-mu analyze` from the command line, at small sizes (one surface, a
//! few runs): the files each sub-command promises exist and parse, the CSV
//! tables agree with summary.json, and a bad argument is refused with its
//! name and a non-zero exit, without a panic.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn runway_mu(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_runway-mu"))
        .args(args)
        .output()
        .unwrap()
}

fn out_dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("runway-mu-analyze-{}", std::process::id()))
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn run_ok(args: &[&str]) -> Output {
    let out = runway_mu(args);
    assert!(
        out.status.success(),
        "runway-mu {}: {}",
        args.join(" "),
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// A CSV table: its header and rows (the `csv` crate, quoted headers).
fn read_csv(p: &Path) -> (Vec<String>, Vec<Vec<String>>) {
    let mut r = csv::Reader::from_path(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    let header = r
        .headers()
        .unwrap()
        .iter()
        .map(str::to_string)
        .collect::<Vec<_>>();
    let rows = r
        .records()
        .map(|x| x.unwrap().iter().map(str::to_string).collect::<Vec<_>>())
        .collect::<Vec<_>>();
    for (i, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), header.len(), "{} row {}: width", p.display(), i + 2);
    }
    (header, rows)
}

fn column<'a>(header: &[String], rows: &'a [Vec<String>], name: &str) -> Vec<&'a str> {
    let i = header
        .iter()
        .position(|h| h == name)
        .unwrap_or_else(|| panic!("no column {name:?} in {header:?}"));
    rows.iter().map(|r| r[i].as_str()).collect()
}

fn read_json(p: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// A PNG (its signature and more than a header) and its SVG twin.
fn check_plot(dir: &Path, stem: &str) {
    let png = std::fs::read(dir.join(format!("{stem}.png"))).unwrap();
    assert!(png.len() > 1000, "{stem}.png: {} bytes", png.len());
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{stem}.png: not a PNG");
    let svg = std::fs::read_to_string(dir.join(format!("{stem}.svg"))).unwrap();
    assert!(
        svg.contains("<svg") && svg.trim_end().ends_with("</svg>"),
        "{stem}.svg: not a complete SVG"
    );
    assert!(
        svg.contains("<path") || svg.contains("<polyline"),
        "{stem}.svg: nothing drawn"
    );
}

#[test]
fn estimation_writes_tables_summary_and_plots_that_agree() {
    let dir = out_dir("estimation");
    let out = run_ok(&[
        "analyze",
        "estimation",
        "--out",
        dir.to_str().unwrap(),
        "--surface",
        "wet",
        "--noise-scale",
        "1",
    ]);
    // Its main table goes to stdout.
    assert!(String::from_utf8_lossy(&out.stdout).contains("| wet"));
    let (header, rows) = read_csv(&dir.join("estimation.csv"));
    // No noise, one noise scale, three crosswinds.
    assert_eq!(rows.len(), 5, "{rows:?}");
    assert!(column(&header, &rows, "surface").iter().all(|s| *s == "wet"));
    let summary = read_json(&dir.join("summary.json"));
    assert_eq!(summary["seed"], 1);
    assert_eq!(summary["fdr_rate_hz"], 8.0);
    let cases = summary["cases"].as_array().expect("cases");
    assert_eq!(cases.len(), rows.len());
    let csv_true = column(&header, &rows, "mu true, full braking");
    let csv_est = column(&header, &rows, "mu est, full braking");
    for (k, c) in cases.iter().enumerate() {
        let s = &c["score"];
        let t = s["mu_true_full_braking"].as_f64().expect("mu_true_full_braking");
        let e = s["mu_est_full_braking"].as_f64().expect("mu_est_full_braking");
        let err = s["error_full_braking"].as_f64().expect("error_full_braking");
        assert!(
            (0.1..1.0).contains(&t) && (0.1..1.0).contains(&e),
            "case {k}: {t} {e}"
        );
        assert!(
            ((e - t) / t - err).abs() < 1e-12,
            "case {k}: error is not (est - true) / true"
        );
        assert!(s["valid_full_braking"].as_u64().unwrap() > 10, "case {k}");
        // The CSV rounds the same numbers to 5 decimals.
        let ct: f64 = csv_true[k].parse().unwrap();
        let ce: f64 = csv_est[k].parse().unwrap();
        assert!(
            (ct - t).abs() <= 5e-6 && (ce - e).abs() <= 5e-6,
            "case {k}: CSV {ct} {ce}, JSON {t} {e}"
        );
    }
    assert_eq!(cases[1]["noise_scale"], 1.0);
    assert!(std::fs::read_to_string(dir.join("estimation.md"))
        .unwrap()
        .contains("| wet"));
    let (_, noise_rows) = read_csv(&dir.join("noise.csv"));
    assert!(!noise_rows.is_empty());
    check_plot(&dir, "mu_time");
}

#[test]
fn monte_carlo_writes_one_row_per_run() {
    let dir = out_dir("monte-carlo");
    run_ok(&[
        "analyze",
        "monte-carlo",
        "--out",
        dir.to_str().unwrap(),
        "--surface",
        "wet",
        "--runs",
        "6",
        "--seed",
        "4",
    ]);
    let (header, rows) = read_csv(&dir.join("runs.csv"));
    assert_eq!(rows.len(), 6);
    let runs: Vec<usize> = column(&header, &rows, "run")
        .iter()
        .map(|r| r.parse().unwrap())
        .collect();
    assert_eq!(runs, (0..6).collect::<Vec<_>>());
    // Every parameter error within the default +-27 % bound.
    for h in header.iter().filter(|h| h.starts_with("error ")) {
        for v in column(&header, &rows, h) {
            let x: f64 = v.parse().unwrap();
            assert!(x.abs() <= 0.27, "{h} = {x}");
        }
    }
    let summary = read_json(&dir.join("summary.json"));
    assert_eq!(summary["runs"], 6);
    assert_eq!(summary["seed"], 4);
    let stats = summary["stats"].as_array().expect("stats");
    assert_eq!(stats.len(), 1);
    assert_eq!(stats[0]["surface"], "wet");
    let (_, mc_rows) = read_csv(&dir.join("monte_carlo.csv"));
    assert_eq!(mc_rows.len(), 1);
    check_plot(&dir, "histogram");
}

#[test]
fn bad_analyze_arguments_are_named() {
    let dir = out_dir("bad");
    let d = dir.to_str().unwrap();
    // Negative values in both forms: the numeric flags take a separate
    // "-2" as their value (clap's allow_negative_numbers), so the error is
    // ours, naming the flag and the value, not clap's "unexpected argument".
    for (args, needle) in [
        (
            vec!["estimation", "--out", d, "--noise-scale=-2"],
            "--noise-scale -2",
        ),
        (
            vec!["estimation", "--out", d, "--noise-scale", "-2"],
            "--noise-scale -2",
        ),
        (vec!["monte-carlo", "--out", d, "--sigma", "-1"], "--sigma -1"),
        (vec!["estimation", "--out", d, "--fdr-rate", "0"], "--fdr-rate 0"),
        (vec!["monte-carlo", "--out", d, "--sigma=-1"], "--sigma -1"),
        (vec!["monte-carlo", "--out", d, "--jobs", "0"], "--jobs 0"),
        (
            vec!["sensitivity", "--out", d, "--param", "wingspan"],
            "--param wingspan",
        ),
        (vec!["estimation", "--out", d, "--surface", "gravel"], "--surface"),
        (vec!["estimation"], "--out"),
    ] {
        let mut all = vec!["analyze"];
        all.extend(&args);
        let out = runway_mu(&all);
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{all:?} succeeded");
        assert!(err.contains(needle), "{all:?}: {err}");
        assert!(!err.contains("panicked"), "{all:?}: {err}");
    }
}
