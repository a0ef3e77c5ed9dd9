//! The `texroll` command as a user runs it.
#![cfg(not(target_arch = "wasm32"))]

use std::process::Command;

const SHARED: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../shared/data/captif_slp_chipseal_station1.dat"
);

/// A fresh scratch folder for one test, named after it and the process.
fn scratch_dir(test: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("texroll-cli-{test}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn texroll(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_texroll")).args(args).output().unwrap()
}

#[test]
fn metrics_json_has_the_documented_fields() {
    let out = texroll(&["metrics", SHARED, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "mpd_mm",
        "etd_mm",
        "rms_mm",
        "ra_mm",
        "rsk",
        "rku",
        "lmi_db",
        "lma_db",
        "lme_db",
        "valid_segments",
        "total_segments",
        "samples",
        "spacing_mm",
        "length_m",
        "interpolated_points",
    ] {
        assert!(v[key].is_number(), "{key}: {}", v[key]);
    }
    let s = &v["spectrum"];
    assert_eq!(
        s["centre_wavelength_mm"].as_array().unwrap().len(),
        s["level_db"].as_array().unwrap().len()
    );
    assert!((v["mpd_mm"].as_f64().unwrap() - 2.8225).abs() < 1e-3);
    assert!((v["etd_mm"].as_f64().unwrap() - (0.2 + 0.8 * v["mpd_mm"].as_f64().unwrap())).abs() < 1e-12);
}

#[test]
fn options_reach_the_core() {
    let out = texroll(&[
        "metrics",
        SHARED,
        "--json",
        "--spike-alpha",
        "6",
        "--envelope",
        "--envelope-curvature-per-m",
        "800",
    ]);
    let cli: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mut request = texroll::AnalysisRequest::default();
    request.texture.mpd.spike_alpha = 6.0;
    request.texture.envelope = Some(texroll::texture::EnvelopeOptions {
        max_curvature_per_m: 800.0,
    });
    let bytes = std::fs::read(SHARED).unwrap();
    let core = serde_json::to_value(texroll::analyse_file(&bytes, &request).unwrap()).unwrap();
    assert_eq!(cli, core);
    let plain = serde_json::to_value(texroll::analyse_file(&bytes, &Default::default()).unwrap()).unwrap();
    assert_ne!(cli["mpd_mm"], plain["mpd_mm"]);
}

#[test]
fn table_output_is_readable() {
    let out = texroll(&["metrics", SHARED]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(text.contains("MPD       2.823 mm"), "{text}");
    assert!(text.contains("4 of 17 segments valid"));
    assert!(text.contains("reference plates") || text.contains("captif-slp"));
}

#[test]
fn errors_go_to_stderr_with_a_failure_code() {
    let dir = scratch_dir("metrics");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "x,z\n0,1\n0.5,abc\n").unwrap();
    let out = texroll(&["metrics", bad.to_str().unwrap(), "--json"]);
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(
        err.ends_with("bad.csv: line 3: column 2: `abc` is not a number\n"),
        "{err}"
    );
    let out = texroll(&["metrics", "/no/such/file"]);
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr).unwrap().contains("/no/such/file"));
    let out = texroll(&["metrics", SHARED, "--spike-alpha", "0"]);
    assert_eq!(
        String::from_utf8(out.stderr).unwrap().lines().last().unwrap(),
        format!("texroll: {SHARED}: parameter `spike_alpha` = 0: must lie between 0.5 and 100")
    );
    let out = texroll(&["rrc", SHARED, "--columns-per-column", "3"]);
    assert!(!out.status.success());
    assert_eq!(
        String::from_utf8(out.stderr).unwrap().lines().last().unwrap(),
        "texroll: parameter `columns_per_column` = 3: must be 1, 2 or 4 (contact columns of 20, 10 or 5 mm)"
    );
    let dir = scratch_dir("bands-scan");
    let scan = dir.join("scan.txt");
    let out = texroll(&[
        "synth",
        "--category",
        "SMA",
        "--width-mm",
        "180",
        "--out",
        scan.to_str().unwrap(),
    ]);
    assert!(out.status.success());
    let out = texroll(&["bands", scan.to_str().unwrap(), "--seeds", "2"]);
    assert!(!out.status.success());
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .ends_with("--seeds makes surrogates of profiles; an area scan has none\n"));
}

/// A category's area takes its chips' tilt law, and a spread beyond the
/// documented range is refused by name (src/texture/chip_tilt.rs).
#[test]
fn a_category_area_takes_its_chip_tilt() {
    let dir = scratch_dir("tilt");
    let area = |sd: &str, name: &str| {
        let path = dir.join(name);
        let out = texroll(&[
            "synth",
            "--category",
            "ISO",
            "--length-m",
            "0.3",
            "--width-mm",
            "100",
            "--spacing-mm",
            "0.5",
            "--line-spacing-mm",
            "0.5",
            "--chip-tilt-sd-deg",
            sd,
            "--out",
            path.to_str().unwrap(),
        ]);
        (out, path)
    };
    let (out, level) = area("0", "level.txt");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (out, tilted) = area("26", "tilted.txt");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let spread = |p: &std::path::Path| {
        let out = texroll(&["lateral", p.to_str().unwrap(), "--json"]);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        v["tops_spread_mm"].as_f64().unwrap()
    };
    let (a, b) = (spread(&level), spread(&tilted));
    assert!(b > 1.5 * a, "spread of the tops: level {a} mm, tilted {b} mm");
    let (out, _) = area("50", "steep.txt");
    assert!(!out.status.success());
    let err = String::from_utf8(out.stderr).unwrap();
    assert!(err.contains("chip_tilt_sd_deg") && err.contains("50"), "{err}");
}

/// `texroll synth` of an area into `dir/name`, `args` then `extra`: its
/// output and the file's text (empty if none was written).
fn synth_area(dir: &std::path::Path, name: &str, args: &[&str], extra: &[&str]) -> (std::process::Output, String) {
    let path = dir.join(name);
    let mut all = vec!["synth", "--out", path.to_str().unwrap()];
    all.extend_from_slice(args);
    all.extend_from_slice(extra);
    let out = texroll(&all);
    (out, std::fs::read_to_string(&path).unwrap_or_default())
}

/// The rows of a height matrix's text, one per line across, mm.
fn matrix_rows(text: &str) -> Vec<Vec<f64>> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| l.split_whitespace().map(|v| v.parse().unwrap()).collect())
        .collect()
}

/// `synth --category --width-mm --mega-like FILE`: the measured road's mega
/// texture laid on the area's centre line is one shape on every line, so the
/// differences between lines are those of the area without it
/// (src/texture/alike_across.rs, `with_common_shape`).
#[test]
fn a_category_area_takes_a_mega_texture_common_to_every_line() {
    let dir = scratch_dir("mega-area");
    let chip = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/captif_chipseal_station1.dat");
    let base = [
        "--category",
        "ISO",
        "--seed",
        "1",
        "--length-m",
        "2.8",
        "--width-mm",
        "20",
        "--spacing-mm",
        "0.5",
        "--line-spacing-mm",
        "1",
    ];
    let area = |extra: &[&str], name: &str| {
        let (out, text) = synth_area(&dir, name, &base, extra);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        text
    };
    let plain = matrix_rows(&area(&[], "plain.txt"));
    let text = area(&["--mega-like", chip], "mega.txt");
    assert!(
        text.contains("laid on the centre line and on every line alike"),
        "{}",
        text.lines().next().unwrap()
    );
    let mega = matrix_rows(&text);
    let c = plain.len() / 2;
    let moved: Vec<f64> = mega[c].iter().zip(&plain[c]).map(|(a, b)| a - b).collect();
    assert!(moved.iter().any(|m| m.abs() > 0.05), "no mega texture laid");
    for (p, m) in plain.iter().zip(&mega) {
        for ((a, b), s) in m.iter().zip(p).zip(&moved) {
            // Five decimals of a millimetre in each file.
            assert!((a - b - s).abs() <= 2e-5, "{a} {b} {s}");
        }
    }
}

/// `synth --category --width-mm --alike-above-mm`: the area's centre line is
/// the one synthesized without it, its header says what was done, and an
/// out-of-range cut-off is refused by name (src/texture/alike_across.rs).
#[test]
fn a_category_area_takes_its_centre_line_s_long_waves() {
    let dir = scratch_dir("alike");
    let base = [
        "--category",
        "SMA",
        "--length-m",
        "1",
        "--width-mm",
        "40",
        "--spacing-mm",
        "0.5",
        "--line-spacing-mm",
        "2",
    ];
    let area = |extra: &[&str], name: &str| synth_area(&dir, name, &base, extra);
    let (out, plain) = area(&[], "plain.txt");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (out, alike) = area(&["--alike-above-mm", "50"], "alike.txt");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    assert!(alike.contains("the centre line's waves above 50 mm along in every line"));
    let (p, a) = (matrix_rows(&plain), matrix_rows(&alike));
    let c = p.len() / 2;
    // The file's five decimals of a millimetre.
    assert!(
        p[c].iter().zip(&a[c]).all(|(x, y)| (x - y).abs() <= 1e-5),
        "the centre line moved"
    );
    assert!(
        p[0].iter().zip(&a[0]).any(|(x, y)| (x - y).abs() > 1e-3),
        "the edge line did not change"
    );
    let (out, _) = area(&["--alike-above-mm", "0.5"], "refused.txt");
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(
        err.contains("alike_above_mm") && err.contains("between 1 and 1000"),
        "{err}"
    );
    // Without an area there are no lines to make alike; surrogates need their length across.
    let sample = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/www/samples/generated_random_macrotexture.txt"
    );
    let refusals: [(&[&str], &str); 2] = [
        (&["--category", "SMA"], "--width-mm"),
        (
            &["--surrogate-of", sample, "--width-mm", "40"],
            "needs --lateral-correlation-mm",
        ),
    ];
    for (args, why) in refusals {
        let (out, _) = synth_area(&dir, "line.csv", args, &["--alike-above-mm", "50"]);
        assert!(!out.status.success(), "{args:?}");
        assert!(String::from_utf8_lossy(&out.stderr).contains(why), "{args:?}");
    }
}

const RANDOM: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/www/samples/generated_random_macrotexture.txt"
);

#[test]
fn tyre_json_summarises_the_model_and_writes_the_asset() {
    let dir = scratch_dir("tyre");
    let asset = dir.join("tyre.bin");
    let out = texroll(&["tyre", "--json", "--out", asset.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let first = v["lowest_modes"][0]["static_hz"].as_f64().unwrap();
    assert!(first > 70.0 && first < 130.0, "{first}");
    // The footprint and its anchors are part of the summary.
    let columns = v["footprint"]["column_load_n"].as_array().unwrap();
    assert_eq!(columns.len(), 8);
    assert!(columns.iter().all(|c| c.as_f64().unwrap() > 0.0), "{columns:?}");
    assert!(v["footprint"]["anchors"].as_array().unwrap().len() >= 5);
    assert_eq!(v["contact_nodes"].as_u64().unwrap(), v["rows"].as_u64().unwrap() * 8);
    assert!((v["load_sum_n"].as_f64().unwrap() - 4100.0).abs() < 1e-6);
    assert!(v["green"]["decay_1pct_samples"].as_u64().unwrap() > 10);
    // The default written here is the bundled asset.
    assert_eq!(std::fs::read(&asset).unwrap(), texroll::tyre::asset::DEFAULT_TYRE_ASSET);
    // Another speed: another time step, another model.
    let out = texroll(&["tyre", "--json", "--speed-kmh", "40"]);
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let ratio = w["time_step_s"].as_f64().unwrap() / v["time_step_s"].as_f64().unwrap();
    assert!((ratio - 2.0).abs() < 1e-12);
    let out = texroll(&["tyre", "--speed-kmh", "500"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("speed_kmh"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn rrc_json_has_the_documented_fields_and_modal_files_must_match_the_speed() {
    let out = texroll(&["rrc", RANDOM, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for key in [
        "rrc_total",
        "rrc_texture",
        "rrc_smooth",
        "power_w",
        "mean_contact_force_n",
        "revolutions",
        "time_step_s",
        "contact_nodes",
        "max_residual_m",
        "wall_time_s",
        "mpd_mm",
        "rms_mm",
        "lma_db",
    ] {
        assert!(v[key].is_number(), "{key}: {}", v[key]);
    }
    assert_eq!(v["converged"], serde_json::Value::Bool(true));
    // The run's tyre's footprint rides along.
    assert_eq!(v["footprint"]["column_load_n"].as_array().unwrap().len(), 8);
    let golden: serde_json::Value = serde_json::from_str(include_str!("golden/random_macro_rrc.json")).unwrap();
    let (a, b) = (
        v["rrc_texture"].as_f64().unwrap(),
        golden["rrc_texture"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-9 * b.abs());
    // A modal file of 80 km/h refuses a run at 60 km/h.
    let dir = scratch_dir("rrc");
    let modal = dir.join("modal.json");
    let out = texroll(&[
        "tyre",
        "--max-circ-order",
        "10",
        "--max-lat-order",
        "2",
        "--export-modal",
        modal.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let out = texroll(&["rrc", RANDOM, "--modal", modal.to_str().unwrap(), "--speed-kmh", "60"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("80 km/h"), "{err}");
    let out = texroll(&["rrc", RANDOM, "--tread-damping-ns-per-m=-1"]);
    assert!(String::from_utf8_lossy(&out.stderr).contains("tread.damping_ns_per_m"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn batch_writes_one_row_per_surface_and_names_failures() {
    let dir = scratch_dir("batch");
    let out_csv = dir.join("rows.csv");
    let missing = dir.join("missing.txt");
    let out = texroll(&[
        "batch",
        RANDOM,
        missing.to_str().unwrap(),
        "--csv",
        out_csv.to_str().unwrap(),
    ]);
    // A surface that failed makes the whole batch fail, its rows written.
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("1 of 2 surfaces failed"));
    let text = std::fs::read_to_string(&out_csv).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3);
    let header: Vec<&str> = lines[0].split(',').collect();
    let first: Vec<&str> = lines[1].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let golden: serde_json::Value = serde_json::from_str(include_str!("golden/random_macro_rrc.json")).unwrap();
    let rrc: f64 = first[col("rrc_texture")].parse().unwrap();
    assert!((rrc - golden["rrc_texture"].as_f64().unwrap()).abs() < 1e-9 * rrc);
    assert_eq!(first[col("converged")], "true");
    assert!(lines[2].contains("missing.txt") && lines[2].contains("No such file"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn regress_fits_the_table_excludes_categories_and_correlates_bands() {
    let dir = scratch_dir("regress");
    let samples = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples");
    for f in [
        "generated_random_macrotexture.txt",
        "generated_sine_10mm.csv",
        "captif_chipseal_station1.dat",
    ] {
        std::fs::copy(format!("{samples}/{f}"), dir.join(f)).unwrap();
    }
    let table = dir.join("surfaces.csv");
    std::fs::write(
        &table,
        "name,profile,measured_rrc,category\n\
         random,generated_random_macrotexture.txt,0.0093,DAC\n\
         sine,generated_sine_10mm.csv,0.0088,ISO\n\
         chip seal,captif_chipseal_station1.dat,0.0105,DRESSING\n",
    )
    .unwrap();
    let out = texroll(&["regress", table.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    // The fit is the least-squares line through the rows' own numbers.
    let rows = v["surfaces"].as_array().unwrap();
    let xs: Vec<f64> = rows.iter().map(|r| r["x"].as_f64().unwrap()).collect();
    let ys: Vec<f64> = rows.iter().map(|r| r["measured_rrc"].as_f64().unwrap()).collect();
    let fit = texroll::stats::linear_fit(&xs, &ys).unwrap();
    assert!((v["regression"]["fit"]["slope"].as_f64().unwrap() - fit.slope).abs() < 1e-12 * fit.slope.abs());
    assert_eq!(v["regression"]["fit"]["n"], 3);
    // The correlation matrix has a unit diagonal.
    let m = v["band_correlation"]["matrix"].as_array().unwrap();
    assert!(!m.is_empty());
    for (i, row) in m.iter().enumerate() {
        assert!((row[i].as_f64().unwrap() - 1.0).abs() < 1e-12);
    }
    // Leaving out the dressing leaves two surfaces.
    let out = texroll(&["regress", table.to_str().unwrap(), "--json", "--exclude", "dressing"]);
    let w: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(w["regression"]["fit"]["n"], 2);
    // A bad table names its line.
    std::fs::write(&table, "name,profile,measured_rrc\nx,generated_sine_10mm.csv,abc\n").unwrap();
    let out = texroll(&["regress", table.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("line 2: measured_rrc `abc`"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn sweep_rebuilds_the_tyre_for_each_speed() {
    let out = texroll(&["sweep", RANDOM, "--speeds-kmh", "40,80", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v.as_array().unwrap();
    assert_eq!(rows.len(), 2);
    // δt = δx / v: twice as long at 40 km/h.
    let ratio = rows[0]["time_step_s"].as_f64().unwrap() / rows[1]["time_step_s"].as_f64().unwrap();
    assert!((ratio - 2.0).abs() < 1e-12);
    let golden: serde_json::Value = serde_json::from_str(include_str!("golden/random_macro_rrc.json")).unwrap();
    let (a, b) = (
        rows[1]["rrc_texture"].as_f64().unwrap(),
        golden["rrc_texture"].as_f64().unwrap(),
    );
    assert!((a - b).abs() < 1e-9 * b, "{a} vs {b}");
    assert_ne!(rows[0]["rrc_texture"], rows[1]["rrc_texture"]);
}

#[test]
fn sweep_of_two_surfaces_gives_each_its_own_rrc_and_runs_repeats_once() {
    let sine = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_sine_10mm.csv");
    let out = texroll(&["sweep", RANDOM, sine, "--speeds-kmh", "80,80", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(rows.len(), 4, "two points (one repeated) × two surfaces");
    let runs = String::from_utf8_lossy(&out.stderr).matches("done").count();
    assert_eq!(runs, 2, "the repeated point runs once per surface");
    // Each surface as `texroll rrc` gives it alone.
    for (row, file) in rows.iter().zip([RANDOM, sine, RANDOM, sine]) {
        assert_eq!(row["surface"], file);
        let alone: serde_json::Value = serde_json::from_slice(&texroll(&["rrc", file, "--json"]).stdout).unwrap();
        let (a, b) = (
            row["rrc_texture"].as_f64().unwrap(),
            alone["rrc_texture"].as_f64().unwrap(),
        );
        assert!((a - b).abs() <= 1e-12 * b.abs(), "{file}: {a} vs {b}");
    }
}

#[test]
fn synth_category_writes_the_core_profile_and_refuses_unknown_names() {
    let dir = scratch_dir("synth");
    let out_file = dir.join("sma.csv");
    let out = texroll(&[
        "synth",
        "--category",
        "sma",
        "--seed",
        "4",
        "--length-m",
        "0.5",
        "--out",
        out_file.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = std::fs::read_to_string(&out_file).unwrap();
    assert!(text.starts_with("# generated by texroll synth: category SMA, chips 4/11 mm, seed 4"));
    let core =
        texroll::texture::category::synthesize(&texroll::texture::category::Category::Sma.recipe(), 4, 0.5, 2e-4)
            .unwrap();
    let back = texroll::profile::read_profile(text.as_bytes(), &Default::default()).unwrap();
    assert_eq!(back.heights_m.len(), core.heights_m.len());
    let bad = texroll(&["synth", "--category", "OGFC", "--out", out_file.to_str().unwrap()]);
    assert!(!bad.status.success());
    let msg = String::from_utf8_lossy(&bad.stderr);
    assert!(msg.contains("category") && msg.contains("OGFC"), "{msg}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bands_refuses_an_unknown_category_by_name() {
    let out = texroll(&["bands", "--category", "cobbles"]);
    assert!(!out.status.success());
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains("category") && msg.contains("cobbles"), "{msg}");
}

/// The random macrotexture sample rewritten as `Distance_m,Height_mm`, a
/// header naming a different unit per column (issue 12's first case).
fn metre_millimetre_file(dir: &std::path::Path) -> std::path::PathBuf {
    let p = texroll::profile::read_profile(
        &std::fs::read(RANDOM).unwrap(),
        &texroll::profile::ReadOptions::default(),
    )
    .unwrap();
    let mut text = String::from("Distance_m,Height_mm\n");
    for (i, z) in p.heights_m.iter().enumerate() {
        text += &format!("{:.6},{:.5}\n", i as f64 * p.spacing_m, z * 1e3);
    }
    let path = dir.join("distance_m_height_mm.csv");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn units_per_column_are_honoured_and_wrong_units_refused_on_every_reading_command() {
    let dir = scratch_dir("units");
    let file = metre_millimetre_file(&dir);
    let f = file.to_str().unwrap();
    let out = texroll(&["metrics", f, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["read"]["x_units"], "m");
    assert_eq!(v["read"]["z_units"], "mm");
    assert_eq!(v["read"]["z_units_source"], "named in the column header");
    assert!((v["rms_mm"].as_f64().unwrap() - 1.206).abs() < 2e-3, "{}", v["rms_mm"]);
    // One unit for both columns (the old reading) makes heights of metres:
    // refused as texture, with the cause named, by metrics and rrc alike.
    for command in ["metrics", "rrc", "batch", "sweep", "bands"] {
        let out = texroll(&[command, f, "--units", "m"]);
        assert!(!out.status.success(), "{command}");
        // batch names the error in its row, the others on stderr.
        let err = String::from_utf8_lossy(&out.stderr) + String::from_utf8_lossy(&out.stdout);
        assert!(
            err.contains("cannot be road texture") && err.contains("Likely cause: the height unit"),
            "{command}: {err}"
        );
    }
    // --z-units puts it right again.
    let out = texroll(&["metrics", f, "--units", "m", "--z-units", "mm", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let again: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(again["rms_mm"], v["rms_mm"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn an_unconverged_run_exits_non_zero_unless_allowed_and_says_why() {
    // A tolerance of 0.01 % and room for one window only: the first window
    // (−0.37 % on this sample) cannot meet it.
    let args = [
        "rrc",
        RANDOM,
        "--max-revolutions",
        "1.5",
        "--load-tolerance",
        "0.0001",
        "--json",
    ];
    let out = texroll(&args);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("did not converge") && err.contains("the load was not met"),
        "{err}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["converged"], false);
    assert!(v["failure"].as_str().unwrap().contains("--max-revolutions"));
    let mut allowed = args.to_vec();
    allowed.push("--allow-unconverged");
    let out = texroll(&allowed);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
}

#[test]
fn a_flat_profile_is_a_smooth_reference_road_with_undefined_shape_metrics() {
    let dir = scratch_dir("flat");
    let file = dir.join("flat.csv");
    let text: String = std::iter::once("x_mm,z_mm\n".to_string())
        .chain((0..4001).map(|i| format!("{},0\n", i as f64 * 0.5)))
        .collect();
    std::fs::write(&file, text).unwrap();
    let out = texroll(&["rrc", file.to_str().unwrap(), "--void-elements", "0", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v["rsk"].is_null() && v["rku"].is_null() && v["lma_db"].is_null());
    assert_eq!(v["rms_mm"], 0.0);
    assert!(v["metrics"]["notes"][0].as_str().unwrap().contains("flat"));
    // A slick tread on a flat road: no texture loss (tests/rolling.rs).
    assert!(v["rrc_texture"].as_f64().unwrap().abs() < 1e-6, "{}", v["rrc_texture"]);
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn the_dump_alone_gives_back_the_tread_law_and_the_tread_dampers_dissipation() {
    // docs/dump.md: an outside reviewer's check of the run from `--dump`.
    let dir = scratch_dir("dump");
    let path = dir.join("dump.json");
    let out = texroll(&["rrc", RANDOM, "--json", "--dump", path.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let dump: serde_json::Value = serde_json::from_slice(&std::fs::read(&path).unwrap()).unwrap();
    let vec =
        |v: &serde_json::Value| -> Vec<f64> { v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect() };
    let rows_of = |v: &serde_json::Value| -> Vec<Vec<f64>> { v.as_array().unwrap().iter().map(vec).collect() };
    let k = dump["run"]["tread"]["stiffness_n_per_m"].as_f64().unwrap();
    let d = dump["run"]["tread"]["damping_ns_per_m"].as_f64().unwrap();
    let dt = dump["time_step_s"].as_f64().unwrap();
    let nt = dump["tyre"]["grid"]["nt"].as_u64().unwrap() as usize;
    let cols = dump["grid"]["column_y_m"].as_array().unwrap().len();
    let s = vec(&dump["undeformed_height_m"]);
    let h = &dump["result"]["node_histories"];
    let (tip, belt, force) = (rows_of(&h["tip_m"]), rows_of(&h["belt_m"]), rows_of(&h["force_n"]));
    let nodes = s.len();
    // Tread compression c = x1 − s − x2; an element moves n_t rows a step,
    // so its compression one step earlier is that of node i − n_t·columns
    // (zero for an element just entered at the leading edge).
    let compression = |x1: &[f64], x2: &[f64]| -> Vec<f64> { (0..nodes).map(|i| x1[i] - s[i] - x2[i]).collect() };
    let mut previous = compression(&vec(&h["tip_before_m"]), &vec(&h["belt_before_m"]));
    let (mut dissipated_j, mut worst_law_n) = (0.0, 0.0f64);
    for step in 0..tip.len() {
        let c = compression(&tip[step], &belt[step]);
        for i in 0..nodes {
            let before = i.checked_sub(nt * cols).map_or(0.0, |j| previous[j]);
            let rate = (c[i] - before) / dt;
            // The Kelvin-Voigt tread law, backward Euler (docs/model.md).
            worst_law_n = worst_law_n.max((force[step][i] - (k * c[i] + d * rate)).abs());
            dissipated_j += d * rate * rate * dt;
        }
        previous = c;
    }
    let window_s = tip.len() as f64 * dt;
    let reported = dump["result"]["energy"]["tread_damping_w"].as_f64().unwrap();
    assert!(worst_law_n < 1e-6, "F = k c + d ċ off by {worst_law_n} N");
    assert!(
        ((dissipated_j / window_s) - reported).abs() < 1e-6 * reported,
        "{} W from the dump, {reported} W reported",
        dissipated_j / window_s
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn area_scans_go_through_metrics_rrc_and_batch() {
    // The random macrotexture as a point list of 45 copies 5 mm apart: the
    // same RRC as the profile (tests/surface.rs), through every command.
    let dir = scratch_dir("scan");
    let p = texroll::profile::read_profile(&std::fs::read(RANDOM).unwrap(), &Default::default()).unwrap();
    let mut text = String::from("x (m),y (m),z (m)\n");
    for iy in 0..45 {
        for (i, z) in p.heights_m.iter().enumerate() {
            text += &format!("{:e},{:e},{:e}\n", i as f64 * p.spacing_m, iy as f64 * 5e-3, z);
        }
    }
    let scan = dir.join("scan.xyz");
    std::fs::write(&scan, text).unwrap();
    let s = scan.to_str().unwrap();
    let golden: serde_json::Value = serde_json::from_str(include_str!("golden/random_macro_rrc.json")).unwrap();
    let want = golden["rrc_texture"].as_f64().unwrap();
    let out = texroll(&["metrics", s, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let m: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(m["lines"].as_array().unwrap().len(), 45);
    assert!((m["areal"]["sq_mm"].as_f64().unwrap() - 1.206).abs() < 2e-3);
    let out = texroll(&["rrc", s, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!((r["rrc_texture"].as_f64().unwrap() - want).abs() < 1e-9 * want);
    assert_eq!(r["wheel_path"]["columns"].as_array().unwrap().len(), 8);
    let csv = dir.join("rows.csv");
    let out = texroll(&["batch", s, "--csv", csv.to_str().unwrap()]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let rows = std::fs::read_to_string(&csv).unwrap();
    let lines: Vec<&str> = rows.lines().collect();
    let header: Vec<&str> = lines[0].split(',').collect();
    let row: Vec<&str> = lines[1].split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rrc: f64 = row[col("rrc_texture")].parse().unwrap();
    assert!((rrc - want).abs() < 1e-9 * want);
    assert!(row[col("rsk")].is_empty(), "a scan's row has no line Rsk");
    std::fs::remove_dir_all(&dir).ok();
}

const EXAMPLE_FRF: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_rubberised_frf.csv");

#[test]
fn road_fit_recovers_the_generated_example_and_rrc_takes_its_road() {
    let dir = scratch_dir("road-fit");
    let fit = dir.join("fit.json");
    let out = texroll(&[
        "road-fit",
        EXAMPLE_FRF,
        "--plate-diameter-mm",
        "40",
        "--json",
        "--out",
        fit.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["fit"]["chosen"]["model"]["kind"], "two-mass");
    // The example's header states the parameters it was generated from.
    for (e, truth) in v["fit"]["chosen"]["estimates"]
        .as_array()
        .unwrap()
        .iter()
        .zip([0.0145, 0.030, 3.2e5, 30.0])
    {
        let (value, se) = (e["value"].as_f64().unwrap(), e["standard_error"].as_f64().unwrap());
        assert!(
            (value - truth).abs() < 3.5 * se,
            "{}: {value} ± {se} vs {truth}",
            e["name"]
        );
    }
    // The band is texroll's own patch at the load, as `texroll tyre` gives it.
    let tyre: serde_json::Value = serde_json::from_slice(&texroll(&["tyre", "--json"]).stdout).unwrap();
    let patch_mm = tyre["footprint"]["patch_length_mm"].as_f64().unwrap();
    let band = &v["band"];
    assert!((band["patch_length_m"].as_f64().unwrap() * 1e3 - patch_mm).abs() < 1e-9);
    assert!((band["f_min_hz"].as_f64().unwrap() - 80.0 / 3.6 / (patch_mm * 1e-3)).abs() < 1e-6);
    assert!(v["band_mean_power_w_per_n2"].as_f64().unwrap() > 0.0);

    let out = texroll(&["rrc", SHARED, "--road", fit.to_str().unwrap(), "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let road = r["road_power_w"].as_f64().unwrap();
    assert!(road > 0.0 && road < r["power_w"].as_f64().unwrap());
}

#[test]
fn road_fit_names_what_is_wrong() {
    let dir = scratch_dir("road-fit-bad");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "f,mag,phase\n100,1,0\n200,oops,0\n").unwrap();
    let out = texroll(&["road-fit", bad.to_str().unwrap(), "--plate-diameter-mm", "40"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("line 3") && err.contains("oops"), "{err}");
    // A profile is no FRF: its header does not name the quantity.
    let out = texroll(&["road-fit", SHARED, "--plate-diameter-mm", "40"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("FRF"));
    // A road file that is not one.
    let out = texroll(&["rrc", SHARED, "--road", bad.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("road file"));
}

const EXAMPLE_CAMPAIGN: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_campaign.csv");

/// The campaign's progress lines on stderr, without their prefix.
fn campaign_progress(stderr: &str) -> Vec<&str> {
    stderr
        .lines()
        .filter_map(|l| l.strip_prefix("texroll campaign: "))
        .collect()
}

#[test]
fn campaign_analyses_the_generated_example_and_names_bad_cells() {
    let dir = scratch_dir("campaign");
    let out = texroll(&[
        "campaign",
        EXAMPLE_CAMPAIGN,
        "--no-model",
        "--exclude",
        "DRESSING",
        "--control",
        "rsk",
        "--correct-to",
        "1",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // Progress (issue 26): a line per surface, counted and named.
    let stderr = String::from_utf8_lossy(&out.stderr);
    let progress = campaign_progress(&stderr);
    assert_eq!(progress.len(), 30, "{stderr}");
    for k in 1..=30 {
        assert!(progress.iter().any(|l| l.starts_with(&format!("{k}/30 "))), "{stderr}");
    }
    assert!(
        progress.iter().all(|l| l.contains(" (synth:") && l.ends_with(") done")),
        "{stderr}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let a = &v["analysis"];
    assert_eq!((a["x"].as_str(), a["y"].as_str()), (Some("rms_mm"), Some("rrc")));
    let kept = &a["pair"]["kept"];
    assert_eq!(kept["n"], 24);
    let ci = kept["slope_ci95"].as_array().unwrap();
    assert!(ci[0].as_f64().unwrap() < 0.78e-3 && 0.78e-3 < ci[1].as_f64().unwrap());
    assert!(a["two_variables"]["slope_x"]["value"].is_number());
    assert_eq!(a["corrected"].as_array().unwrap().len(), 30);
    // The surfaces file: every column, one row a surface.
    let csv = std::fs::read_to_string(dir.join("surfaces.csv")).unwrap();
    assert_eq!(csv.lines().count(), 31);
    assert!(csv
        .lines()
        .next()
        .unwrap()
        .starts_with("name,category,profile,rrc,l_cpx,srt,mpd_mm"));
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("analysis.json")).unwrap()).unwrap();
    assert_eq!(json["analysis"]["pair"]["kept"]["slope"], kept["slope"]);
    // The table says what it found, in words.
    let out = texroll(&["campaign", EXAMPLE_CAMPAIGN, "--no-model", "--exclude", "DRESSING"]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains("kept surfaces  n  24") && text.contains("Theil-Sen"),
        "{text}"
    );
    // A row without a profile prints nothing; the others count without it.
    let partial = dir.join("partial.csv");
    std::fs::write(
        &partial,
        "name;profile;RRC [-]\nA;synth:SMA:1;0,010\nB;;0,012\nC;synth:SMA:2;0,011\nD;synth:SMA:3;0,012\n",
    )
    .unwrap();
    let out = texroll(&["campaign", partial.to_str().unwrap(), "--no-model"]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    let progress = campaign_progress(&stderr);
    assert_eq!(progress.len(), 3, "{stderr}");
    assert!(
        progress.iter().all(|l| l.contains("/3 ") && !l.contains(" B ")),
        "{stderr}"
    );
    assert!(progress.iter().any(|l| l.contains(" A (synth:SMA:1) done")), "{stderr}");
    let bad = dir.join("bad.csv");
    std::fs::write(&bad, "name;profile;RRC [-]\nA;synth:SMA:1;0,01\nB;synth:SMA:2;zero\n").unwrap();
    let out = texroll(&["campaign", bad.to_str().unwrap(), "--no-model"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("row 2 (`B`), column `RRC [-]`: `zero` is not a number"));
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn batch_reads_json_lines_on_stdin_as_a_map_step_and_gives_the_files_rows() {
    // issue 15, "Also": `batch --stdin-jsonl` is a plain map step (RDD.pipe,
    // GNU parallel --pipe): one CSV row per record, in order, a bad record
    // a row with its error. The record of a file's heights gives the file's row.
    use std::io::Write;
    let profile = texroll::profile::read_profile(
        &std::fs::read(RANDOM).unwrap(),
        &texroll::profile::ReadOptions::default(),
    )
    .unwrap();
    let heights_mm: Vec<f64> = profile.heights_m.iter().map(|z| z * 1e3).collect();
    let record = serde_json::json!({
        "name": "random", "spacing_mm": profile.spacing_m * 1e3,
        "start_mm": profile.start_m * 1e3, "heights_mm": heights_mm,
    });
    let input = format!("{record}\n{{\"spacing_mm\": 0.5, \"heights_mm\": [1, 2]}}\n\nnot json\n");
    let mut child = Command::new(env!("CARGO_BIN_EXE_texroll"))
        .args(["batch", "--stdin-jsonl"])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(input.as_bytes()).unwrap();
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(1), "bad records make the exit status 1");
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<Vec<String>> = text.lines().map(|l| l.split(',').map(String::from).collect()).collect();
    assert_eq!(rows.len(), 4, "{text}");
    let col = |name: &str| rows[0].iter().position(|c| c == name).unwrap();
    assert_eq!(rows[1][0], "random");
    assert_eq!(rows[2][0], "line 2");
    assert!(rows[2][col("error")].contains("100 mm"), "{}", rows[2][col("error")]);
    assert_eq!(rows[3][0], "line 4");
    assert!(rows[3][col("error")].starts_with("line 4:"));
    let file = String::from_utf8(texroll(&["batch", RANDOM]).stdout).unwrap();
    let file_row: Vec<&str> = file.lines().nth(1).unwrap().split(',').collect();
    for key in ["mpd_mm", "rms_mm", "rrc_total", "rrc_texture"] {
        let (a, b): (f64, f64) = (rows[1][col(key)].parse().unwrap(), file_row[col(key)].parse().unwrap());
        assert!((a - b).abs() <= 1e-12 * b.abs(), "{key}: {a} vs {b}");
    }
}

#[test]
fn batch_with_a_request_file_runs_that_request_unevenness_filter_included() {
    // `batch --request` is what the Spark job broadcasts: its fields, the
    // unevenness filter's among them, are the run's, not the CLI defaults.
    let chip = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/captif_chipseal_station1.dat");
    let dir = scratch_dir("batch-request");
    let request = dir.join("request.json");
    std::fs::write(
        &request,
        r#"{"tyre": {"operating_point": {"speed_kmh": 60.0}}, "unevenness_cutoff_mm": null}"#,
    )
    .unwrap();
    let cell = |out: std::process::Output, key: &str| -> f64 {
        let text = String::from_utf8(out.stdout).unwrap();
        let mut lines = text.lines();
        let header: Vec<&str> = lines.next().unwrap().split(',').collect();
        let row: Vec<&str> = lines.next().unwrap().split(',').collect();
        row[header.iter().position(|h| *h == key).unwrap()].parse().unwrap()
    };
    let from_file = cell(
        texroll(&["batch", "--request", request.to_str().unwrap(), chip]),
        "rrc_texture",
    );
    let rrc = texroll(&["rrc", chip, "--json", "--speed-kmh", "60", "--keep-unevenness"]);
    let want: serde_json::Value = serde_json::from_slice(&rrc.stdout).unwrap();
    assert_eq!(from_file, want["rrc_texture"].as_f64().unwrap());
    let filtered = cell(texroll(&["batch", "--speed-kmh", "60", chip]), "rrc_texture");
    assert!(
        (filtered - from_file).abs() > 1e-6 * from_file,
        "the filter changes the chip seal's RRC"
    );
    // The options the request replaces are refused beside it.
    let both = texroll(&[
        "batch",
        "--request",
        request.to_str().unwrap(),
        "--speed-kmh",
        "50",
        chip,
    ]);
    assert!(!both.status.success());
}

#[test]
fn rrc_takes_the_pattern_across_a_centre_rib_and_staggered_blocks() {
    // Issue 13's tread options on the CLI: a rib of every column is the
    // slick (--void-elements 0), to the bit.
    let sine = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_sine_10mm.csv");
    let json = |args: &[&str]| -> serde_json::Value {
        let out = texroll(&[&["rrc", sine, "--json"], args].concat());
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    let ribs = json(&["--rib-columns", "8"]);
    let slick = json(&["--void-elements", "0"]);
    assert_eq!(ribs["rrc_texture"], slick["rrc_texture"]);
    let staggered = json(&["--column-stagger-elements", "3"]);
    assert_ne!(staggered["rrc_texture"], json(&[])["rrc_texture"]);
    for bad in [
        texroll(&["rrc", sine, "--rib-columns", "99"]),
        texroll(&["rrc", sine, "--rib-columns", "3"]),
    ] {
        assert!(!bad.status.success());
        assert!(String::from_utf8_lossy(&bad.stderr).contains("tread.rib_columns"));
    }
    let split = texroll(&[
        "rrc",
        sine,
        "--columns-per-column",
        "2",
        "--column-stagger-elements",
        "3",
    ]);
    assert!(!split.status.success() && String::from_utf8_lossy(&split.stderr).contains("--columns-per-column"));
}

/// The run's threads (texroll::parallel, TEXROLL_THREADS) change nothing
/// but its time: the quasi-static start's positions and an area scan's
/// lines give the same result, to the bit, on one thread and on all.
#[test]
fn results_do_not_depend_on_the_threads() {
    let dir = scratch_dir("threads");
    let scan = dir.join("scan.txt");
    let out = texroll(&[
        "synth",
        "--category",
        "DAC",
        "--seed",
        "2",
        "--length-m",
        "1",
        "--width-mm",
        "180",
        "--spacing-mm",
        "0.5",
        "--line-spacing-mm",
        "1",
        "--out",
        scan.to_str().unwrap(),
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let sample = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/www/samples/generated_random_macrotexture.txt"
    );
    for file in [sample, scan.to_str().unwrap()] {
        let run = |threads: Option<&str>| {
            let mut cmd = Command::new(env!("CARGO_BIN_EXE_texroll"));
            cmd.args(["rrc", file, "--json"]);
            if let Some(n) = threads {
                cmd.env("TEXROLL_THREADS", n);
            }
            let out = cmd.output().unwrap();
            assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
            let mut v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
            v.as_object_mut().unwrap().remove("wall_time_s");
            v
        };
        let one = run(Some("1"));
        assert_eq!(one, run(Some("4")), "{file}: 1 thread against 4");
        assert_eq!(one, run(None), "{file}: 1 thread against the machine's cores");
    }
}

#[test]
fn the_belt_damping_ratio_is_a_checked_option_of_its_own() {
    // Out of range: refused, naming the parameter.
    let out = texroll(&["tyre", "--belt-damping-ratio", "0.9"]);
    assert!(!out.status.success());
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains("tyre.damping_ratio"), "{msg}");
    // It replaces α, so the two are not given together.
    let both = texroll(&["tyre", "--belt-damping-ratio", "0.03", "--belt-alpha-per-s", "300"]);
    assert!(!both.status.success());
    assert!(String::from_utf8_lossy(&both.stderr).contains("cannot be used with"));
    // The tyre reports the law it runs with.
    let ok = texroll(&["tyre", "--belt-damping-ratio", "0.03"]);
    assert!(ok.status.success(), "{}", String::from_utf8_lossy(&ok.stderr));
    assert!(String::from_utf8_lossy(&ok.stdout).contains("ζ = 0.03 every mode"));
}

#[test]
fn the_tread_loss_factor_is_checked_and_replaces_the_damper() {
    let out = texroll(&["rrc", RANDOM, "--tread-loss-factor", "0.9"]);
    assert!(!out.status.success());
    let msg = String::from_utf8_lossy(&out.stderr);
    assert!(msg.contains("tread.loss_factor"), "{msg}");
    let both = texroll(&[
        "rrc",
        RANDOM,
        "--tread-loss-factor",
        "0.2",
        "--tread-damping-ns-per-m",
        "5",
    ]);
    assert!(!both.status.success());
    assert!(String::from_utf8_lossy(&both.stderr).contains("cannot be used with"));
    // A modal file's modes carry their own damping: ζ beside it is refused.
    let modal = texroll(&["rrc", RANDOM, "--modal", "x.json", "--belt-damping-ratio", "0.03"]);
    assert!(!modal.status.success());
    assert!(String::from_utf8_lossy(&modal.stderr).contains("their own damping"));
}

/// `texroll tyre --against-tir`: the tyre beside a fitted tyre's property
/// file at the same load, inflation and speed, each value with its keys.
#[test]
fn tyre_against_a_property_file_gives_the_files_formulas() {
    let tir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/tno_205_60_r15_keys.tir");
    let out = texroll(&["tyre", "--against-tir", tir, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["against_property_file"].as_array().unwrap();
    let file = |q: &str| {
        rows.iter().find(|r| r["quantity"] == q).unwrap()["file"]
            .as_f64()
            .unwrap()
    };
    // ../shared/SOURCES.md §2 at 4100 N, 2 bar, 80 km/h.
    assert!((file("contact length") - 139.0).abs() < 1.0);
    assert!((file("deflection") - 21.0).abs() < 0.5);
    assert!((file("belt translation mode (n = 1, q = 0)") - 76.63).abs() < 1e-9);
    assert!((file("smooth-road RRC") - 0.00965).abs() < 1e-5);
    let texroll_patch = rows[0]["texroll"].as_f64().unwrap();
    assert_eq!(texroll_patch, v["footprint"]["patch_length_mm"].as_f64().unwrap());
    // A file without a key the model needs is refused, naming it.
    let dir = scratch_dir("tir");
    let broken = dir.join("broken.tir");
    let text = std::fs::read_to_string(tir).unwrap().replace("FREQ_LONG", "FREQ_LONGX");
    std::fs::write(&broken, text).unwrap();
    let out = texroll(&["tyre", "--against-tir", broken.to_str().unwrap()]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("[STRUCTURAL] FREQ_LONG is missing"));
}

/// `--tyre-file`: a fitted tyre's property file builds the tyre (the ring
/// on its sidewalls, identified from the file's rigid ring) and gives the
/// The tyre's construction flags (the parameter table's group `tyre`) set
/// the tyre; with a property file, a flag given is the run's over the
/// file's value, and `identified_from_file` says so.
#[test]
fn construction_flags_build_the_tyre_and_are_the_runs_over_a_files() {
    let json = |args: &[&str]| -> serde_json::Value {
        let out = texroll(args);
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        serde_json::from_slice(&out.stdout).unwrap()
    };
    // T = p R: the circumferential tension follows the radius given.
    let own = json(&["tyre", "--radius-mm", "330", "--json"]);
    assert_eq!(own["spec"]["tyre"]["radius_m"], 0.33);
    assert!((own["tension_circ_n_per_m"].as_f64().unwrap() - 2e5 * 0.33).abs() < 1e-9);
    let tir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/tno_205_60_r15_keys.tir");
    let file = json(&["tyre", "--tyre-file", tir, "--json"]);
    let over = json(&[
        "tyre",
        "--tyre-file",
        tir,
        "--radius-mm",
        "320",
        "--ring-damping-ratio",
        "0.06",
        "--json",
    ]);
    assert_eq!(file["spec"]["tyre"]["radius_m"], 0.3135);
    assert_eq!(over["spec"]["tyre"]["radius_m"], 0.32);
    assert_eq!(over["spec"]["tyre"]["ring"]["damping_ratio"], 0.06);
    // What a flag does not name stays the file's.
    assert_eq!(
        over["spec"]["tyre"]["section_width_m"],
        file["spec"]["tyre"]["section_width_m"]
    );
    let translation = |v: &serde_json::Value| {
        v["lowest_modes"]
            .as_array()
            .unwrap()
            .iter()
            .find(|m| m["n"] == 1 && m["q"] == 0)
            .unwrap()["damping_ratio"]
            .clone()
    };
    assert_eq!(translation(&over), 0.06);
    let keys = |v: &serde_json::Value, field: &str| {
        v["identified_from_file"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| r["field"] == field)
            .unwrap()["keys"]
            .clone()
    };
    assert_eq!(
        keys(&over, "tyre.tyre.radius_m"),
        "given, over the file's 0.3135 (UNLOADED_RADIUS)"
    );
    assert_eq!(keys(&over, "tyre.tyre.section_width_m"), "WIDTH");
    assert_eq!(keys(&file, "tyre.tyre.radius_m"), "UNLOADED_RADIUS");
    // A --modal file is its own tyre: a flag that builds one is refused beside it.
    let sample = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_sine_10mm.csv");
    let out = texroll(&["rrc", sample, "--modal", "modes.json", "--radius-mm", "330"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("--radius-mm builds the tyre"));
    // Out of its range: refused, naming the field.
    let out = texroll(&["tyre", "--radius-mm", "700"]);
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("tyre.tyre.radius_m` = 0.7: must lie between 0.15 and 0.6"));
}

/// smooth-road RRC; `tyre --json` says what it took from which keys.
#[test]
fn a_tyre_file_builds_the_ring_and_gives_the_smooth_rrc() {
    let tir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/tno_205_60_r15_keys.tir");
    let out = texroll(&["tyre", "--tyre-file", tir, "--inflation-kpa", "220", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["spec"]["tyre"]["belt_edges"], "ring");
    assert_eq!(v["spec"]["tyre"]["radius_m"], 0.3135);
    let translation = v["lowest_modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["n"] == 1 && m["q"] == 0)
        .unwrap();
    // At the file's NOMPRES, the ring's translation is FREQ_LONG at DAMP_LONG.
    assert!((translation["static_hz"].as_f64().unwrap() - 76.63).abs() < 1e-9);
    assert!((translation["damping_ratio"].as_f64().unwrap() - 0.04881).abs() < 1e-12);
    let rows = v["identified_from_file"].as_array().unwrap();
    let keys = |field: &str| rows.iter().find(|r| r["field"] == field).unwrap()["keys"].clone();
    assert_eq!(keys("tyre.tyre.radius_m"), "UNLOADED_RADIUS");
    assert_eq!(keys("tyre.tyre.ring.damping_ratio"), "DAMP_LONG");
    // My/(Fz R0) at 4100 N, 2.2 bar, 80 km/h from QSY (Besselink et al. 2010).
    let rrc = v["rrc_smooth"].as_f64().unwrap();
    assert!((rrc - 0.00931).abs() < 5e-5, "{rrc}");
    // A run adds it, and says so.
    let sample = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/generated_sine_10mm.csv");
    let out = texroll(&["rrc", sample, "--tyre-file", tir, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let r: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(r["rrc_smooth_from_file"], true);
    assert!((r["rrc_smooth"].as_f64().unwrap() - 0.00965).abs() < 1e-5);
    // A smooth-road RRC given is the run's, over the file's moment.
    let given: serde_json::Value = serde_json::from_slice(
        &texroll(&["rrc", sample, "--tyre-file", tir, "--rrc-smooth", "0.007", "--json"]).stdout,
    )
    .unwrap();
    assert_eq!(given["rrc_smooth"], 0.007);
    assert_eq!(given["rrc_smooth_from_file"], false);
    // texroll's own tyre keeps the constant.
    let own: serde_json::Value = serde_json::from_slice(&texroll(&["rrc", sample, "--json"]).stdout).unwrap();
    assert_eq!(own["rrc_smooth"], 0.008);
    assert_eq!(own["rrc_smooth_from_file"], false);
    // A file without a key the ring needs is refused, naming it.
    let dir = scratch_dir("tyre-file");
    let broken = dir.join("broken.tir");
    let text = std::fs::read_to_string(tir).unwrap().replace("BELT_IYY", "BELT_IYYX");
    std::fs::write(&broken, text).unwrap();
    let out = texroll(&["rrc", sample, "--tyre-file", broken.to_str().unwrap()]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("tyre.file") && err.contains("[INERTIA] BELT_IYY is missing"),
        "{err}"
    );
}

/// `texroll lateral` of the real transverse profiles and of an area, and
/// `synth --surrogate-of --width-mm` with a lateral correlation (issue 29).
#[test]
fn lateral_statistics_of_transverse_profiles_and_of_a_correlated_area() {
    let real = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../shared/data/captif_transverse_cpx_demo.csv"
    );
    let out = texroll(&["lateral", real, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["of"], "transverse profiles");
    assert_eq!(v["lines"], 9);
    assert!(
        (v["correlation_length_mm"].as_f64().unwrap() - 11.15).abs() < 0.01,
        "{v}"
    );
    // Below 50 mm across: the band's length, and what was taken out.
    let out = texroll(&["lateral", real, "--cutoff-mm", "50", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        (v["correlation_length_mm"].as_f64().unwrap() - 1.53).abs() < 0.01,
        "{v}"
    );
    assert_eq!(v["long_waves"]["cutoff_mm"], 50.0);
    assert!(
        (v["long_waves"]["variance_share"].as_f64().unwrap() - 0.53).abs() < 0.01,
        "{v}"
    );
    let text = String::from_utf8_lossy(&texroll(&["lateral", real, "--cutoff-mm", "50"]).stdout).into_owned();
    assert!(text.contains("the waves longer than 50 mm across"), "{text}");
    let refused = texroll(&["lateral", real, "--cutoff-mm", "0"]);
    assert!(!refused.status.success());
    assert!(String::from_utf8_lossy(&refused.stderr).contains("--cutoff-mm 0: must lie within 1-1000 mm"));
    let dir = scratch_dir("lateral");
    let sample = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/www/samples/generated_random_macrotexture.txt"
    );
    let area = dir.join("area.txt");
    // An area of surrogates of the sample, 40 mm wide, with `extra`'s options.
    let synth_with = |extra: &[&str]| {
        let out = area.to_str().unwrap();
        let mut args = vec![
            "synth",
            "--surrogate-of",
            sample,
            "--width-mm",
            "40",
            "--line-spacing-mm",
            "1",
            "--out",
            out,
        ];
        args.extend_from_slice(extra);
        texroll(&args)
    };
    let synth = |l: &str| synth_with(&["--lateral-correlation-mm", l]);
    assert!(synth("4").status.success());
    let v: serde_json::Value =
        serde_json::from_slice(&texroll(&["lateral", area.to_str().unwrap(), "--json"]).stdout).unwrap();
    assert_eq!(v["of"], "an area scan's lines across");
    assert!(v["lines"].as_u64().unwrap() > 100, "{v}");
    // Every line alike: no texture across, said so.
    assert!(synth("inf").status.success());
    let flat = texroll(&["lateral", area.to_str().unwrap()]);
    assert!(!flat.status.success());
    assert!(String::from_utf8_lossy(&flat.stderr).contains("no line of 3 points or more with texture"));
    // A correlation length of 0 is refused by name.
    let zero = synth("0");
    assert!(String::from_utf8_lossy(&zero.stderr).contains("lateral_correlation_mm"));
    // The long waves alike in every line: written, and a cut of 0 refused by name.
    let alike = |mm: &str| synth_with(&["--lateral-correlation-mm", "4", "--alike-above-mm", mm]);
    assert!(alike("50").status.success());
    assert!(std::fs::read_to_string(&area)
        .unwrap()
        .contains("waves above 50 mm alike in every line"));
    assert!(String::from_utf8_lossy(&alike("0").stderr).contains("alike_above_mm"));
}

/// Load control takes one more attempt whenever its settling and the
/// measured windows still fit in max_revolutions: the ring of the TNO file
/// on the chip seal starts 1.3 % off the load, and its second window (8.5
/// revolutions in all) fits in the default 10.
#[test]
fn load_control_takes_the_last_attempt_that_fits() {
    let chip = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/captif_chipseal_station1.dat");
    let tir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/tno_205_60_r15_keys.tir");
    let out = texroll(&["rrc", chip, "--tyre-file", tir, "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(run["converged"], true);
    let offsets = run["histories"]["offset_m"].as_array().unwrap();
    let changes = offsets.windows(2).filter(|w| w[0] != w[1]).count();
    assert_eq!(changes, 1, "the premise: one correction of the start offset");
    let revolutions = run["revolutions"].as_f64().unwrap();
    assert!(revolutions > 8.0 && revolutions <= 10.0, "{revolutions}");
}

/// The same at its boundary with two measured windows: another attempt
/// (2228 steps of settling and two windows of 1686) does not fit in the
/// 5279 steps 10 revolutions leave after the first window, so the run ends
/// unconverged and says so; with 11 revolutions it fits and converges.
#[test]
fn load_control_does_not_start_an_attempt_its_windows_cannot_finish() {
    let chip = concat!(env!("CARGO_MANIFEST_DIR"), "/www/samples/captif_chipseal_station1.dat");
    let tir = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/tno_205_60_r15_keys.tir");
    let out = texroll(&["rrc", chip, "--tyre-file", tir, "--windows", "2", "--json"]);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("the load was not met") && !err.contains("needs more than"),
        "{err}"
    );
    let out = texroll(&[
        "rrc",
        chip,
        "--tyre-file",
        tir,
        "--windows",
        "2",
        "--max-revolutions",
        "11",
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let run: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(run["converged"], true);
    assert_eq!(run["rrc_texture_windows"].as_array().map(Vec::len), Some(2));
}
