//! An area whose every line along the road has a measured profile's
//! spectrum, and whose lines are correlated across by exp(−|Δy|/ℓ) for a
//! chosen correlation length ℓ (issue 29). It is the study of how the 3D
//! run depends on how alike the texture is across the tread: ℓ → ∞ is the
//! 2D run's extrusion (every line the same), ℓ → 0 lines as independent as
//! the scan's spacing allows.
//!
//! The lines are a first-order autoregression across of random-phase
//! surrogates s_j of the profile ([`super::synth::surrogate`], each of the
//! profile's amplitude spectrum):
//!
//! ```text
//! h_0 = s_0,   h_j = ρ h_{j−1} + √(1 − ρ²) s_j,   ρ = exp(−Δy/ℓ)
//! ```
//!
//! so that every line has the profile's spectrum in expectation and
//! corr(h_j, h_k) = ρ^|j−k| = exp(−|y_j − y_k|/ℓ): the exponential
//! (Ornstein-Uhlenbeck) covariance across, the AR(1) process of Box,
//! Jenkins & Reinsel (Time Series Analysis, §3.2.4) sampled at Δy. The
//! covariance is separable (the same across at every wavelength along), a
//! model's simplification: a real road's stones make short waves less
//! alike across than long ones. With `alike_above_m`, the waves longer than
//! it are the first line's in every line and only the shorter ones are
//! mixed: at 50 mm, the mega texture and the unevenness (ISO 13473-1: above
//! 50 mm) stay alike across a tread and the macrotexture decorrelates.

use super::synth::surrogate;
use crate::error::{check_range, Error};
use crate::profile::{Profile, Surface};

/// The area of module docs: `profile`'s spectrum along, correlation length
/// `correlation_m` across (`f64::INFINITY`: the extrusion of one
/// surrogate), `width_m` wide at `line_spacing_m`, reproducible by `seed`;
/// waves longer than `alike_above_m` alike in every line (`f64::INFINITY`:
/// every wavelength mixed).
pub fn laterally_correlated(
    profile: &Profile,
    correlation_m: f64,
    width_m: f64,
    line_spacing_m: f64,
    seed: u64,
    alike_above_m: f64,
) -> Result<Surface, Error> {
    let ny = area_lines(profile, correlation_m, width_m, line_spacing_m, alike_above_m)?;
    let mut line = surrogate(profile, seed).heights_m;
    let nx = line.len();
    let rho = (-line_spacing_m / correlation_m).exp();
    let fresh = (1.0 - rho * rho).max(0.0).sqrt();
    if fresh == 0.0 {
        // ℓ = ∞: the extrusion of the first surrogate, to the bit.
        let mut s = Surface::extruded(profile.spacing_m, &line, ny, line_spacing_m);
        s.report.format = "synthesized".into();
        return Ok(s);
    }
    // The recursion mixes the zero-mean short waves; the mean and the long
    // waves (the first line's) are added once, so that every line keeps the
    // profile's mean (a mixed mean would grow across by √((1 + ρ)/(1 − ρ))).
    let (common, short) = split_at(&line, profile.spacing_m, alike_above_m);
    line = short;
    let mut s = Surface::extruded(profile.spacing_m, &vec![0.0; nx], ny, line_spacing_m);
    s.report.format = "synthesized".into();
    for j in 0..ny {
        if j > 0 {
            step_across(&mut line, profile, line_seed(seed, j), rho, alike_above_m);
        }
        set_line(&mut s, j, &line, &common);
    }
    Ok(s)
}

/// The same area built around the measured line itself (issue 29's
/// real-data area): `profile` is the centre line, to round-off, and its
/// neighbours follow from it by the same recursion outward both ways,
///
/// ```text
/// h_c = z,   h_{c±j} = ρ h_{c±(j−1)} + √(1 − ρ²) s_{c±j},
/// ```
///
/// which gives the same exp(−|Δy|/ℓ) across: a stationary AR(1) read
/// backwards is the same AR(1) (Box, Jenkins & Reinsel, §3.2.4), and the
/// two sides' innovations are independent given the centre, so lines on
/// either side correlate by ρ^a ρ^b = ρ^(a+b). The
/// profile's mean, and with `alike_above_m` its long waves, are in every
/// line. Unlike the surrogates, the measured line is not periodic over its
/// length: its run wraps it at its own seam, as a 2D run of it does.
pub fn around_measured_line(
    profile: &Profile,
    correlation_m: f64,
    width_m: f64,
    line_spacing_m: f64,
    seed: u64,
    alike_above_m: f64,
) -> Result<Surface, Error> {
    let ny = area_lines(profile, correlation_m, width_m, line_spacing_m, alike_above_m)?;
    let nx = profile.heights_m.len();
    let mut s = Surface::extruded(profile.spacing_m, &vec![0.0; nx], ny, line_spacing_m);
    let centre = ny / 2;
    let rho = (-line_spacing_m / correlation_m).exp();
    let (common, short) = split_at(&profile.heights_m, profile.spacing_m, alike_above_m);
    set_line(&mut s, centre, &short, &common);
    for side in [1i64, -1] {
        let mut line = short.clone();
        let mut j = centre as i64 + side;
        while (0..ny as i64).contains(&j) {
            step_across(&mut line, profile, line_seed(seed, j as usize), rho, alike_above_m);
            set_line(&mut s, j as usize, &line, &common);
            j += side;
        }
    }
    s.report.format = "measured centre line, synthesized neighbours".into();
    Ok(s)
}

/// One step of the recursion across (module docs): `line`'s short waves
/// become ρ of themselves plus √(1 − ρ²) of a fresh surrogate's, the
/// surrogate of `line_seed`. At ρ = 1 (ℓ = ∞) the line stays as it is and
/// no surrogate is drawn.
fn step_across(line: &mut [f64], profile: &Profile, line_seed: u64, rho: f64, alike_above_m: f64) {
    let fresh = (1.0 - rho * rho).max(0.0).sqrt();
    if fresh == 0.0 {
        return;
    }
    let (_, new) = split_at(
        &surrogate(profile, line_seed).heights_m,
        profile.spacing_m,
        alike_above_m,
    );
    for (h, n) in line.iter_mut().zip(&new) {
        *h = rho * *h + fresh * n;
    }
}

/// Line `j` of `s`: `short` plus the waves every line shares.
fn set_line(s: &mut Surface, j: usize, short: &[f64], common: &[f64]) {
    let nx = s.nx;
    for ((out, h), c) in s.heights_m[j * nx..(j + 1) * nx].iter_mut().zip(short).zip(common) {
        *out = h + c;
    }
}

/// The lines of an area `width_m` wide at `line_spacing_m`, once its
/// parameters are checked (each named in its error).
fn area_lines(
    profile: &Profile,
    correlation_m: f64,
    width_m: f64,
    line_spacing_m: f64,
    alike_above_m: f64,
) -> Result<usize, Error> {
    if alike_above_m.is_nan() || alike_above_m <= 0.0 {
        return Err(Error::parameter(
            "alike_above_mm",
            alike_above_m * 1e3,
            "must be above 0 (inf: every wavelength mixed across)",
        ));
    }
    if correlation_m.is_nan() || correlation_m <= 0.0 {
        return Err(Error::parameter(
            "lateral_correlation_mm",
            correlation_m * 1e3,
            "must be above 0 (inf: every line alike, the 2D run's extrusion)",
        ));
    }
    check_range("width_mm", width_m * 1e3, 10.0, 1000.0)?;
    check_range("line_spacing_mm", line_spacing_m * 1e3, 0.01, 50.0)?;
    let ny = (width_m / line_spacing_m).round() as usize + 1;
    let nx = profile.heights_m.len();
    if nx * ny > crate::profile::MAX_SAMPLES {
        return Err(Error::parameter(
            "width_mm",
            width_m * 1e3,
            format!("{nx} × {ny} points: more than {}", crate::profile::MAX_SAMPLES),
        ));
    }
    Ok(ny)
}

/// `z` as (its mean and the waves longer than `cutoff_m`, the shorter
/// waves), split by its discrete Fourier transform over its own length, over
/// which a surrogate is periodic; `f64::INFINITY` keeps only the mean.
pub(crate) fn split_at(z: &[f64], spacing_m: f64, cutoff_m: f64) -> (Vec<f64>, Vec<f64>) {
    use rustfft::num_complex::Complex;
    let n = z.len();
    let mut spectrum: Vec<Complex<f64>> = z.iter().map(|&v| Complex::new(v, 0.0)).collect();
    crate::util::fft::forward(n).process(&mut spectrum);
    // Harmonic k has the wavelength n Δx / k: long where k < n Δx / cutoff.
    let long_below = (n as f64 * spacing_m / cutoff_m).ceil() as usize;
    let mut long = spectrum.clone();
    for (k, (l, s)) in long.iter_mut().zip(spectrum.iter_mut()).enumerate() {
        let harmonic = k.min(n - k);
        if harmonic == 0 || harmonic < long_below {
            *s = Complex::new(0.0, 0.0);
        } else {
            *l = Complex::new(0.0, 0.0);
        }
    }
    let back = |mut c: Vec<Complex<f64>>| {
        crate::util::fft::inverse(n).process(&mut c);
        c.iter().map(|v| v.re / n as f64).collect::<Vec<f64>>()
    };
    (back(long), back(spectrum))
}

/// The seed of line j of the area of `seed` (j > 0 in a surrogate area,
/// any j but the centre around a measured line): SplitMix64 of both
/// (Steele, Lea & Flood, OOPSLA 2014), so that two areas' lines never share
/// a surrogate (seed + j would make the area of seed 2 that of seed 1
/// shifted by a line).
fn line_seed(seed: u64, j: usize) -> u64 {
    let mut z = seed ^ (j as u64).wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::lateral::lateral_stats;

    fn profile() -> Profile {
        // A broadband line: a surrogate of a sum of sines, 0.5 m at 0.5 mm.
        let mut p = Profile::flat(0.5e-3, 0.5);
        for (i, z) in p.heights_m.iter_mut().enumerate() {
            let x = i as f64 * 0.5e-3;
            *z = (1..40)
                .map(|k| (std::f64::consts::TAU * k as f64 * x / 0.05 + k as f64).sin() / k as f64)
                .sum::<f64>()
                * 1e-4;
        }
        p
    }

    #[test]
    fn infinite_correlation_is_the_extrusion_of_one_surrogate() {
        let p = profile();
        let s = laterally_correlated(&p, f64::INFINITY, 0.1, 5e-3, 3, f64::INFINITY).unwrap();
        let first = &s.heights_m[..s.nx];
        assert!(first == &surrogate(&p, 3).heights_m[..]);
        assert!(s.heights_m.chunks(s.nx).all(|l| l == first));
    }

    #[test]
    fn lines_are_correlated_across_by_the_length_asked() {
        // Across at x = const: the lateral lines of the area.
        let p = profile();
        let s = laterally_correlated(&p, 4e-3, 0.4, 0.5e-3, 7, f64::INFINITY).unwrap();
        let across: Vec<Vec<f64>> = (0..s.nx).step_by(10).map(|ix| s.across(ix)).collect();
        let l = lateral_stats(&across, 0.5e-3, 5e-3)
            .unwrap()
            .correlation_length_mm
            .unwrap();
        assert!((l - 4.0).abs() < 0.4, "{l}");
        // Along, each line keeps the profile's power (in expectation).
        let power = |z: &[f64]| z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
        let mean_line_power = s.heights_m.chunks(s.nx).map(power).sum::<f64>() / s.ny as f64;
        let p0 = power(&surrogate(&p, 7).heights_m);
        assert!((mean_line_power / p0 - 1.0).abs() < 0.1, "{}", mean_line_power / p0);
        assert!(laterally_correlated(&p, 0.0, 0.4, 0.5e-3, 7, f64::INFINITY).is_err());
    }

    #[test]
    fn waves_longer_than_the_cut_are_alike_in_every_line() {
        // The test profile's waves are 50/k mm: above 20 mm, k = 1 and 2.
        let p = profile();
        let a = laterally_correlated(&p, 1e-3, 0.05, 1e-3, 5, 20e-3).unwrap();
        let lines: Vec<&[f64]> = a.heights_m.chunks(a.nx).collect();
        let (long0, _) = split_at(lines[0], p.spacing_m, 20e-3);
        for line in &lines[1..] {
            let (long, short) = split_at(line, p.spacing_m, 20e-3);
            let gap = long.iter().zip(&long0).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            assert!(gap < 1e-15, "{gap}");
            // The short waves differ from line to line.
            assert!(short.iter().zip(lines[0]).any(|(s, z)| (s - z).abs() > 1e-6));
        }
        assert!(laterally_correlated(&p, 1e-3, 0.05, 1e-3, 5, 0.0).is_err());
    }

    #[test]
    fn the_measured_line_is_the_centre_and_its_neighbours_are_correlated_by_the_length_asked() {
        let p = profile();
        let a = around_measured_line(&p, 4e-3, 0.4, 0.5e-3, 7, f64::INFINITY).unwrap();
        let centre = &a.heights_m[(a.ny / 2) * a.nx..(a.ny / 2 + 1) * a.nx];
        let gap = centre
            .iter()
            .zip(&p.heights_m)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(gap < 1e-15, "{gap}");
        let across: Vec<Vec<f64>> = (0..a.nx).step_by(10).map(|ix| a.across(ix)).collect();
        let l = lateral_stats(&across, 0.5e-3, 5e-3)
            .unwrap()
            .correlation_length_mm
            .unwrap();
        assert!((l - 4.0).abs() < 0.4, "{l}");
        // Across the centre: lines c − 1 and c + 1 correlate by ρ², as lines
        // two apart on one side do; over 40 areas, since one pair's sample
        // correlation of this few-harmonic line is noisy. (Two sides drawing
        // the same surrogates would give about 1.)
        let rho = (-0.5e-3f64 / 4e-3).exp();
        let corr = |u: &[f64], v: &[f64]| {
            let some = |z: &[f64]| z.iter().map(|&x| Some(x)).collect::<Vec<_>>();
            crate::stats::correlation::pearson(&some(u), &some(v)).0.unwrap()
        };
        let (mut across, mut one_side) = (0.0, 0.0);
        for seed in 1..=40 {
            let b = around_measured_line(&p, 4e-3, 10e-3, 0.5e-3, seed, f64::INFINITY).unwrap();
            let c = b.ny / 2;
            across += corr(b.line(c - 1), b.line(c + 1)) / 40.0;
            one_side += corr(b.line(c), b.line(c + 2)) / 40.0;
        }
        assert!((across - rho * rho).abs() < 0.05, "{across} vs {}", rho * rho);
        assert!((one_side - rho * rho).abs() < 0.05, "{one_side} vs {}", rho * rho);
        // ℓ = ∞: every line the measured one.
        let x = around_measured_line(&p, f64::INFINITY, 0.1, 5e-3, 3, f64::INFINITY).unwrap();
        for line in x.heights_m.chunks(x.nx) {
            let gap = line
                .iter()
                .zip(&p.heights_m)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            assert!(gap < 1e-15, "{gap}");
        }
    }

    #[test]
    fn every_line_keeps_the_profiles_mean_and_two_seeds_share_no_line() {
        // A profile 95 mm below its zero, as a laser's range offset puts it.
        let mut p = profile();
        p.heights_m.iter_mut().for_each(|z| *z -= 0.095);
        let mean = |z: &[f64]| z.iter().sum::<f64>() / z.len() as f64;
        let own = mean(&surrogate(&p, 1).heights_m);
        let a = laterally_correlated(&p, 50e-3, 0.2, 2e-3, 1, f64::INFINITY).unwrap();
        for line in a.heights_m.chunks(a.nx) {
            assert!((mean(line) - own).abs() < 1e-12, "{} vs {own}", mean(line));
        }
        let b = laterally_correlated(&p, 2e-3, 0.2, 2e-3, 2, f64::INFINITY).unwrap();
        let c = laterally_correlated(&p, 2e-3, 0.2, 2e-3, 1, f64::INFINITY).unwrap();
        for (k, line) in b.heights_m.chunks(b.nx).enumerate().skip(1) {
            assert!(c.heights_m.chunks(c.nx).all(|other| other != line), "line {k}");
        }
    }
}
