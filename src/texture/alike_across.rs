//! The waves longer than a cut-off along the road, made alike across an
//! area: every line takes the centre line's.
//!
//! A synthesized category's area lays its stones at random, so its waves
//! longer than about 50 mm along the road (the random thickening and
//! thinning of the chip layer) are independent from line to line beyond a
//! chip's width. On a road the long waves of a layer laid on its base
//! course by one paver and roller pass are shared across a tyre's width;
//! ISO 13473-1 puts the megatexture at 50-500 mm. How much of them is shared
//! was not found measured, so this is the other bound of the synthesis: the
//! areas as synthesized have none alike, this makes all of them alike. The
//! split is the unevenness filter's zero-phase Butterworth
//! ([`super::unevenness::split_unevenness`]): each line keeps its waves
//! below the cut-off and takes the centre line's above it, so the centre
//! line is unchanged (its two parts add up to it) and a run of it in 2D is
//! the same run. The filter's edge is soft: a line keeps a share
//! (λc/λ)⁴/(1 + (λc/λ)⁴) of its own long waves, 6 % of the amplitude at
//! twice the cut-off, 0.4 % at four times.

use crate::profile::Surface;

/// `surface` with its waves along x longer than about `cutoff_m` replaced by
/// those of its centre line (line `ny / 2`, the line the 2D comparisons
/// take), in every line.
pub fn long_waves_alike_across(surface: &Surface, cutoff_m: f64) -> Surface {
    let split = |line: &[f64]| super::unevenness::split_unevenness(line, surface.spacing_x_m, cutoff_m);
    let (_, centre_long) = split(surface.line(surface.ny / 2));
    let mut out = surface.clone();
    for iy in 0..surface.ny {
        let (kept, _) = split(surface.line(iy));
        let row = &mut out.heights_m[iy * surface.nx..(iy + 1) * surface.nx];
        for ((z, k), l) in row.iter_mut().zip(&kept).zip(&centre_long) {
            *z = k + l;
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::category::Category;
    use crate::texture::category_area::synthesize_area;
    use crate::texture::chip_tilt::TiltLaw;

    fn correlation(a: &[f64], b: &[f64]) -> f64 {
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
        let (ma, mb) = (mean(a), mean(b));
        let cov: f64 = a.iter().zip(b).map(|(x, y)| (x - ma) * (y - mb)).sum();
        let var = |v: &[f64], m: f64| v.iter().map(|x| (x - m).powi(2)).sum::<f64>();
        cov / (var(a, ma) * var(b, mb)).sqrt()
    }

    /// On an SMA area the long waves of lines 40 mm apart are independent as
    /// synthesized and nearly one wave once made alike (what the filter's
    /// soft edge leaves of each line's own, module docs); the short waves
    /// stay each line's own, and the centre line is the one synthesized, to
    /// rounding.
    #[test]
    fn the_long_waves_become_the_centre_line_s_and_the_short_ones_stay() {
        let (area, _) = synthesize_area(&Category::Sma.recipe(), TiltLaw::MEASURED, 1, 1.0, 0.1, 0.5e-3, 2e-3).unwrap();
        let alike = long_waves_alike_across(&area, 50e-3);
        let c = area.ny / 2;
        let centre_error = area
            .line(c)
            .iter()
            .zip(alike.line(c))
            .fold(0.0f64, |e, (a, b)| e.max((a - b).abs()));
        assert!(centre_error < 1e-15, "{centre_error}");
        let parts =
            |s: &Surface, iy: usize| super::super::unevenness::split_unevenness(s.line(iy), s.spacing_x_m, 50e-3);
        let (far, near) = (c - 20, c);
        let before = correlation(&parts(&area, far).1, &parts(&area, near).1);
        let after = correlation(&parts(&alike, far).1, &parts(&alike, near).1);
        assert!(before.abs() < 0.3, "long waves 40 mm apart as synthesized: {before}");
        assert!(after > 0.95, "long waves 40 mm apart made alike: {after}");
        let short_before = correlation(&parts(&area, far).0, &parts(&alike, far).0);
        assert!(short_before > 0.99, "a line's short waves are its own: {short_before}");
    }
}
