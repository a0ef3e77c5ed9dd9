//! The data of the text forms (LRFI, LDFI): fixed-width fields, each row
//! starting a new 80-character record and wrapped over as many as its
//! channels need; a field starting with `*` is a missing value (OpenCRG 1.2,
//! crg-txt sample files).

use super::super::reader::truncate;
use super::super::{ReadError, MAX_SAMPLES};

/// The data as rows of channel values (NaN where missing), from the
/// fixed-width records after the separator.
pub(super) fn parse_records(
    lines: &[&str],
    start: usize,
    width: usize,
    per_record: usize,
    channels: usize,
) -> Result<Vec<Vec<f64>>, ReadError> {
    let records_per_row = channels.div_ceil(per_record);
    let mut rows = Vec::new();
    let mut row: Vec<f64> = Vec::with_capacity(channels);
    let mut row_line = 0;
    for (k, raw) in lines.iter().enumerate().skip(start) {
        let line = raw.trim_end_matches('\r');
        // No comments here: a record may start with `**unused**`.
        if line.trim().is_empty() {
            continue;
        }
        if row.is_empty() {
            row_line = k + 1;
        }
        let wanted = (channels - row.len()).min(per_record);
        let chars: Vec<char> = line.chars().collect();
        if chars.len() < wanted * width {
            return Err(ReadError::Line {
                line: k + 1,
                message: format!(
                    "expected {wanted} fields of {width} characters (the row of line {row_line} has {channels} channels), \
                     found {} characters",
                    chars.len()
                ),
            });
        }
        for f in 0..wanted {
            let field: String = chars[f * width..(f + 1) * width].iter().collect();
            let field = field.trim();
            let value = if field.starts_with('*') {
                f64::NAN
            } else {
                field
                    .parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| ReadError::Line {
                        line: k + 1,
                        message: format!("field {}: {} is not a number", f + 1, truncate(field, 24)),
                    })?
            };
            row.push(value);
        }
        if row.len() == channels {
            rows.push(std::mem::replace(&mut row, Vec::with_capacity(channels)));
            if rows.len() * channels > MAX_SAMPLES {
                return Err(ReadError::TooManySamples {
                    samples: rows.len() * channels,
                    limit: MAX_SAMPLES,
                });
            }
        }
    }
    if !row.is_empty() {
        return Err(ReadError::Line {
            line: row_line,
            message: format!(
                "the last row stops after {} of its {channels} channels ({records_per_row} records a row)",
                row.len()
            ),
        });
    }
    Ok(rows)
}
