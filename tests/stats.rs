//! Regression statistics against closed forms and a textbook data set.

use texroll::stats::linear_fit;

#[test]
fn exact_line_is_recovered_with_r2_one() {
    let x = [0.5, 1.0, 1.5, 2.5];
    let y: Vec<f64> = x.iter().map(|v| 0.008 + 0.78e-3 * v).collect();
    let f = linear_fit(&x, &y).unwrap();
    assert!((f.slope - 0.78e-3).abs() < 1e-15);
    assert!((f.intercept - 0.008).abs() < 1e-15);
    assert!((f.r_squared - 1.0).abs() < 1e-12);
    assert!(f.slope_std_error.unwrap() < 1e-12);
}

#[test]
fn anscombe_first_set() {
    // F. J. Anscombe, "Graphs in statistical analysis", The American
    // Statistician 27 (1973): set I gives y = 3.00 + 0.500 x, R² = 0.667,
    // slope standard error 0.118 (t = 4.24 with 9 degrees of freedom).
    let x = [10.0, 8.0, 13.0, 9.0, 11.0, 14.0, 6.0, 4.0, 12.0, 7.0, 5.0];
    let y = [8.04, 6.95, 7.58, 8.81, 8.33, 9.96, 7.24, 4.26, 10.84, 4.82, 5.68];
    let f = linear_fit(&x, &y).unwrap();
    assert!((f.slope - 0.5001).abs() < 5e-5, "{}", f.slope);
    assert!((f.intercept - 3.0001).abs() < 5e-4, "{}", f.intercept);
    assert!((f.r_squared - 0.6665).abs() < 5e-4, "{}", f.r_squared);
    assert!((f.slope_std_error.unwrap() - 0.1179).abs() < 5e-4);
    assert!((f.t_slope.unwrap() - 4.24).abs() < 0.01);
    assert_eq!(f.n, 11);
}

#[test]
fn bad_inputs_are_named() {
    assert!(linear_fit(&[1.0], &[2.0])
        .unwrap_err()
        .to_string()
        .contains("at least 2"));
    assert!(linear_fit(&[1.0, 1.0], &[2.0, 3.0])
        .unwrap_err()
        .to_string()
        .contains("equal"));
    assert!(linear_fit(&[1.0, 2.0], &[2.0])
        .unwrap_err()
        .to_string()
        .contains("2 x values and 1 y"));
    // Points without numbers are left out, not propagated as NaN.
    let f = linear_fit(&[1.0, 2.0, f64::NAN, 3.0], &[1.0, 2.0, 5.0, 3.0]).unwrap();
    assert_eq!(f.n, 3);
    assert!((f.slope - 1.0).abs() < 1e-12);
}
