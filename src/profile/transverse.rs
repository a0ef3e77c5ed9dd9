//! Transverse profiles as a line laser across the wheel path writes them:
//! lines in pairs, a timestamp and the lateral positions (mm), then the same
//! timestamp and the heights (mm), comma separated, no header. It is the
//! layout of the CAPTIF CPX trailer's test data (captif-slp,
//! `tests/data/transverse_profiles/`; `../shared/data/README.md`).

use crate::error::ReadError;

/// Transverse lines read: heights in metres on one lateral spacing.
#[derive(Debug, Clone, PartialEq)]
pub struct TransverseLines {
    pub spacing_m: f64,
    pub lines: Vec<Vec<f64>>,
}

fn bad(line: usize, message: impl Into<String>) -> ReadError {
    ReadError::Line {
        line,
        message: message.into(),
    }
}

/// Reads the pairs of lines (module docs). The positions must be evenly
/// spaced (to 1 % of a step) and every pair's the same; a height line
/// shorter or longer than its positions is refused, naming its line.
pub fn read_transverse(text: &str) -> Result<TransverseLines, ReadError> {
    let rows: Vec<(usize, Vec<f64>)> = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty())
        .map(|(i, l)| {
            let numbers = l
                .split(',')
                .map(|v| {
                    v.trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|x| x.is_finite())
                        .ok_or_else(|| bad(i + 1, format!("`{}` is not a finite number", v.trim())))
                })
                .collect::<Result<Vec<f64>, _>>()?;
            Ok((i + 1, numbers))
        })
        .collect::<Result<_, ReadError>>()?;
    if rows.len() < 2 || rows.len() % 2 != 0 {
        let last = rows.last().map_or(1, |(line, _)| *line);
        return Err(bad(
            last,
            "transverse profiles come in pairs of lines: positions, then heights",
        ));
    }
    let mut spacing_m = None;
    let mut lines = Vec::new();
    for pair in rows.chunks(2) {
        let ((at, positions), (hat, heights)) = (&pair[0], &pair[1]);
        if positions.len() < 4 {
            return Err(bad(
                *at,
                "a line of positions needs a timestamp and at least 3 positions",
            ));
        }
        if heights.len() != positions.len() || positions[0] != heights[0] {
            return Err(bad(
                *hat,
                format!(
                    "a height line must follow its positions' line with the same timestamp and as many numbers ({} there, {} here)",
                    positions.len(),
                    heights.len()
                ),
            ));
        }
        let y = &positions[1..];
        let step = (y[y.len() - 1] - y[0]) / (y.len() - 1) as f64;
        if step.is_nan() || step <= 0.0 || y.windows(2).any(|w| ((w[1] - w[0]) - step).abs() > 0.01 * step) {
            return Err(bad(*at, "the lateral positions must increase in even steps"));
        }
        if spacing_m.is_some_and(|s: f64| (s - step * 1e-3).abs() > 1e-6 * s) {
            return Err(bad(*at, "every line must have the same lateral spacing"));
        }
        spacing_m = Some(step * 1e-3);
        lines.push(heights[1..].iter().map(|z| z * 1e-3).collect());
    }
    Ok(TransverseLines {
        spacing_m: spacing_m.unwrap_or(0.0),
        lines,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pairs_are_read_and_a_short_height_line_is_named() {
        let text = "1,0,0.5,1,1.5\n1,-95,-95.2,-95.1,-95\n2,0,0.5,1,1.5\n2,-94,-94.1,-94.3,-94\n";
        let t = read_transverse(text).unwrap();
        assert_eq!(t.lines.len(), 2);
        assert!((t.spacing_m - 0.5e-3).abs() < 1e-15);
        assert_eq!(t.lines[1][2], -94.3e-3);
        let e = read_transverse("1,0,0.5,1,1.5\n1,-95,-95.2\n").unwrap_err().to_string();
        assert!(e.contains("line 2"), "{e}");
        let e = read_transverse("1,0,0.5,1,1.5\n1,-95,nan,-95.1,-95\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 2") && e.contains("finite"), "{e}");
        let e = read_transverse("1,0,0.5,1,1.5\n1,-95,-95.2,-95.1,-95\n2,0,0.5,1,1.5\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("line 3") && e.contains("pairs"), "{e}");
    }
}
