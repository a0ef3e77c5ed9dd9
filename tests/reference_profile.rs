//! The real CAPTIF chip-seal profile of ../shared/data against the values
//! captif-slp 0.22 gives for it (../shared/data/README.md), and the golden
//! file the wasm test compares with.
#![cfg(not(target_arch = "wasm32"))]

mod common;

use common::{json_close, CAPTIF_STATION1, CAPTIF_STATION1_GOLDEN};
use texroll::profile::{read_profile, LengthUnit, ReadOptions};
use texroll::texture::MpdOptions;
use texroll::{analyse_file, AnalysisRequest};

fn request(alpha: f64, trim_plates: bool) -> AnalysisRequest {
    let mut r = AnalysisRequest::default();
    r.texture.mpd = MpdOptions {
        spike_alpha: alpha,
        ..MpdOptions::default()
    };
    r.read.trim_plates = trim_plates;
    r
}

#[test]
fn reads_the_captif_file() {
    let p = read_profile(CAPTIF_STATION1, &ReadOptions::default()).unwrap();
    let r = &p.report;
    assert_eq!(r.format, "captif-slp");
    assert_eq!((r.x_units, r.z_units), (LengthUnit::Mm, LengthUnit::Mm));
    assert_eq!(r.z_units_source, "named in the column header");
    assert_eq!(r.rows, 51290);
    assert!((r.native_spacing_mm - 0.0375).abs() < 1e-3);
    assert!(!r.resampled);
    // Plates from 27 to 68 mm and 1881 to 1920 mm; 2 mm margin.
    let (start, end) = r.plates_trimmed_mm.unwrap();
    assert!(
        (start - 70.3).abs() < 0.1 && (end - 1878.7).abs() < 0.1,
        "{start} {end}"
    );
    assert!(p.heights_m.iter().all(|z| z.abs() < 0.03), "no plate left");
    assert_eq!(r.metadata[0], ("Road Name".to_string(), "CAPTIF".to_string()));
    // Drop-outs between the plates, all interpolated.
    assert!(r.dropout_points > 2000 && r.dropout_points == p.dropout.iter().filter(|&&d| d).count());
}

#[test]
fn mpd_matches_captif_slp_at_both_spike_constants() {
    // (alpha, MPD of captif-slp, its valid segments of 19)
    for (alpha, mpd_ref, valid_ref) in [(3.0, 2.822, 4), (6.0, 2.904, 15)] {
        for trim in [true, false] {
            let r = analyse_file(CAPTIF_STATION1, &request(alpha, trim)).unwrap();
            let mpd = r.mpd_mm.unwrap();
            assert!((mpd / mpd_ref - 1.0).abs() < 0.02, "alpha {alpha} trim {trim}: {mpd}");
            assert_eq!(r.valid_segments, valid_ref, "alpha {alpha} trim {trim}");
            // Untrimmed, the plate baselines count (invalid); trimmed, they are gone.
            assert_eq!(r.total_segments, if trim { 17 } else { 19 });
        }
    }
}

#[test]
fn plates_do_not_reach_the_amplitude_metrics() {
    let with = analyse_file(CAPTIF_STATION1, &request(3.0, false)).unwrap();
    let without = analyse_file(CAPTIF_STATION1, &request(3.0, true)).unwrap();
    // 47 mm plates dominate RMS and skew the heights upwards.
    assert!(with.rms_mm > 3.0 * without.rms_mm && with.rsk.unwrap() > 2.0);
    // A chip seal: RMS of a few mm, heights between -7 and +5 mm.
    assert!((1.0..4.0).contains(&without.rms_mm), "{}", without.rms_mm);
    assert!(
        without.lma_db.unwrap() > without.lme_db.unwrap(),
        "chip seal: macro dominates"
    );
}

#[test]
fn native_metrics_equal_the_golden_file() {
    let report = analyse_file(CAPTIF_STATION1, &AnalysisRequest::default()).unwrap();
    let actual = serde_json::to_value(&report).unwrap();
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/golden/captif_station1_metrics.json");
    if std::env::var_os("TEXROLL_UPDATE_GOLDEN").is_some() {
        std::fs::write(path, serde_json::to_string_pretty(&actual).unwrap() + "\n").unwrap();
        return;
    }
    let golden: serde_json::Value = serde_json::from_str(CAPTIF_STATION1_GOLDEN).unwrap();
    json_close(&actual, &golden, 1e-12, "").unwrap();
}
