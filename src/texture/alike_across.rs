//! The waves longer than a cut-off along the road, made alike across an
//! area: every line takes the centre line's.
//!
//! A synthesized category's area lays its stones at random, so its waves
//! longer than about 50 mm along the road (the random thickening and
//! thinning of the chip layer) are its lines' own, independent beyond a
//! chip's width. On a road, the megatexture of one layer laid on its base
//! is likely shared across a tyre's width (ISO 13473-1 puts megatexture at
//! 50-500 mm), but how much of it is shared was not found measured. Here all
//! of an area's long waves are made alike. On chip areas this is no clean
//! bound of that: their long waves are mostly the mean height's rise and
//! fall with the stones' density, while their tops lie in the roller's
//! plane, so the centre line's long waves lift and lower the other lines'
//! tops, which its own tops do not do (with level chips the 3D run then
//! exceeds the 2D one; docs/validation.md, "Long waves alike across the
//! tread"). A common base shape added to every line, the centre line
//! included, is the test this does not make.
//!
//! The split is by the discrete Fourier transform over the line's own
//! length ([`super::correlated_area::split_at`]): the rolling run wraps the
//! road round (src/rolling/along.rs), so a line is one period of the road
//! it rolls. Each line keeps its harmonics shorter than the cut-off and
//! takes the centre line's mean and longer harmonics: the split is exact,
//! every line's long waves are the centre line's, its short waves its own,
//! and the centre line is unchanged (its two parts add up to it, to
//! rounding), so a 2D run of it is the same run.

use crate::error::{check_range, Error};
use crate::profile::Surface;

/// Refuses a cut-off outside 1-1000 mm (README, "Limits"), by name.
pub fn check_cutoff_mm(cutoff_mm: f64) -> Result<(), Error> {
    check_range("alike_above_mm", cutoff_mm, 1.0, 1000.0).map(|_| ())
}

/// `surface` with its waves along x longer than `cutoff_m` (and its mean)
/// replaced by those of its centre line (line `ny / 2`, the line the 2D
/// comparisons take), in every line ([`check_cutoff_mm`]).
pub fn long_waves_alike_across(surface: &Surface, cutoff_m: f64) -> Result<Surface, Error> {
    check_cutoff_mm(cutoff_m * 1e3)?;
    let split = |line: &[f64]| super::correlated_area::split_at(line, surface.spacing_x_m, cutoff_m);
    let (centre_long, _) = split(surface.line(surface.ny / 2));
    let mut out = surface.clone();
    for iy in 0..surface.ny {
        let (_, short) = split(surface.line(iy));
        let row = &mut out.heights_m[iy * surface.nx..(iy + 1) * surface.nx];
        for ((z, s), l) in row.iter_mut().zip(&short).zip(&centre_long) {
            *z = s + l;
        }
    }
    Ok(out)
}

/// `surface` with `shape_m` (one height per point along x) added to every
/// line, the centre line included: a base shape common to the whole width,
/// which the 2D run of the centre line meets as the 3D run does (the test
/// [`long_waves_alike_across`] does not make on chip areas).
pub fn with_common_shape(surface: &Surface, shape_m: &[f64]) -> Result<Surface, Error> {
    if shape_m.len() != surface.nx {
        return Err(Error::Analysis(format!(
            "a common shape of {} points for lines of {}",
            shape_m.len(),
            surface.nx
        )));
    }
    let mut out = surface.clone();
    for row in out.heights_m.chunks_exact_mut(surface.nx) {
        row.iter_mut().zip(shape_m).for_each(|(z, s)| *z += s);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::category::Category;
    use crate::texture::category_area::synthesize_area;
    use crate::texture::chip_tilt::TiltLaw;
    use crate::texture::correlated_area::split_at;

    fn correlation(a: &[f64], b: &[f64]) -> f64 {
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let (ma, mb) = (mean(a), mean(b));
        let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
        let var = |v: &[f64], m: f64| v.iter().map(|x| (x - m).powi(2)).sum::<f64>();
        cov / (var(a, ma) * var(b, mb)).sqrt()
    }

    /// On an SMA area, the long waves of lines 40 mm and more apart are far
    /// from alike as synthesized (mean correlation over 20 pairs), and are
    /// the centre line's once made alike; each line's short waves stay its
    /// own, and the centre line is the one synthesized, to rounding.
    #[test]
    fn the_long_waves_become_the_centre_line_s_and_the_short_ones_stay() {
        let (area, _) = synthesize_area(&Category::Sma.recipe(), TiltLaw::MEASURED, 1, 1.0, 0.2, 0.5e-3, 2e-3).unwrap();
        let alike = long_waves_alike_across(&area, 50e-3).unwrap();
        let c = area.ny / 2;
        let parts = |s: &Surface, iy: usize| split_at(s.line(iy), s.spacing_x_m, 50e-3);
        let max_diff = |a: &[f64], b: &[f64]| a.iter().zip(b).fold(0.0f64, |e, (x, y)| e.max((x - y).abs()));
        assert!(max_diff(area.line(c), alike.line(c)) < 1e-15);
        let pairs: Vec<(usize, usize)> = (0..20).map(|k| (k, k + 20 + (k % 3) * 10)).collect();
        let mean_correlation = |s: &Surface| {
            pairs
                .iter()
                .map(|&(a, b)| correlation(&parts(s, a).0, &parts(s, b).0))
                .sum::<f64>()
                / pairs.len() as f64
        };
        let before = mean_correlation(&area);
        assert!(
            before.abs() < 0.15,
            "long waves 40-80 mm apart as synthesized: {before}"
        );
        for iy in [0, c - 7, area.ny - 1] {
            // The split is exact: the new line's long waves are the centre's,
            // its short waves its own (both to rounding of 1e-3 m heights).
            assert!(max_diff(&parts(&alike, iy).0, &parts(&area, c).0) < 1e-15, "line {iy}");
            assert!(max_diff(&parts(&alike, iy).1, &parts(&area, iy).1) < 1e-15, "line {iy}");
        }
        assert!(long_waves_alike_across(&area, 0.0).is_err());
        assert!(long_waves_alike_across(&area, f64::NAN).is_err());
    }

    /// A common shape moves every line by itself, the differences between
    /// lines not at all; a shape of the wrong length is refused.
    #[test]
    fn a_common_shape_is_on_every_line() {
        let (area, _) =
            synthesize_area(&Category::Iso.recipe(), TiltLaw::MEASURED, 2, 0.3, 0.05, 0.5e-3, 1e-3).unwrap();
        let shape: Vec<f64> = (0..area.nx).map(|i| 1e-4 * (i as f64 * 0.01).sin()).collect();
        let laid = with_common_shape(&area, &shape).unwrap();
        for iy in 0..area.ny {
            for (ix, s) in shape.iter().enumerate() {
                let moved = laid.line(iy)[ix] - area.line(iy)[ix];
                assert!((moved - s).abs() < 1e-18, "line {iy} point {ix}");
            }
        }
        assert!(with_common_shape(&area, &shape[1..]).is_err());
    }
}
