//! The data of the binary forms (KRBI, KDBI and their L variants): IEEE 754
//! values, 4 or 8 bytes each, one row of all channels after another, NaN
//! where nothing was measured.
//!
//! What the reference implementation does (OpenCRG 1.2, crgLoader.c and
//! ipl_read.m / ipl_write.m), and texroll with it:
//!
//! - values are big-endian, with no marker in the file (the loader swaps
//!   bytes on little-endian machines; ipl_read opens the file 'ieee-be');
//! - a K(ernel) row is exactly channels × value bytes, rows packed with no
//!   gap; an L(ong) row is rounded up to a whole number of 80-byte records
//!   (`calcRecordSize`);
//! - the writer pads the end with NaN to a whole multiple of 80 bytes;
//! - the number of rows is the header's (u from REFERENCE_LINE_START_U to
//!   REFERENCE_LINE_END_U by the increment) where it states them, and the
//!   loader refuses data with fewer; else it is the whole rows of the data,
//!   less trailing rows that hold only NaN (the padding), as ipl_read.
//!
//! A file written little-endian by a writer that breaks the rule would read
//! as noise; texroll reads it in the byte order whose every value is a
//! plausible number, and says so in the report's notes.

use super::super::{ReadError, MAX_SAMPLES};

/// The byte order the values were read in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum ByteOrder {
    Big,
    Little,
}

/// The values of the binary data, row by row, and how they were read.
pub(super) struct BinaryData {
    pub rows: Vec<Vec<f64>>,
    pub order: ByteOrder,
    /// Trailing rows of NaN only, taken as the writer's padding.
    pub padding_rows: usize,
}

/// What the header says of the data's layout.
pub(super) struct Layout {
    /// Bytes per value: 4 (R) or 8 (D).
    pub value_bytes: usize,
    /// L records: each row rounded up to whole 80-byte records.
    pub long: bool,
    pub channels: usize,
    /// Rows the header's u range states, with the line of
    /// REFERENCE_LINE_END_U.
    pub stated_rows: Option<(usize, usize)>,
    /// Offset of the data in the file, for messages.
    pub offset: usize,
}

impl Layout {
    fn row_bytes(&self) -> usize {
        let packed = self.channels * self.value_bytes;
        if self.long {
            packed.div_ceil(80) * 80
        } else {
            packed
        }
    }
}

/// A magnitude no channel of a road file reaches (global coordinates in m
/// stay below 1e8), and one below which a nonzero value is noise: a value
/// outside them is read in the wrong byte order.
const LARGEST: f64 = 1e8;
const SMALLEST: f64 = 1e-20;

fn plausible(v: f64) -> bool {
    v.is_nan() || v == 0.0 || (SMALLEST..LARGEST).contains(&v.abs())
}

fn value(bytes: &[u8], order: ByteOrder) -> f64 {
    match (bytes.len(), order) {
        (4, ByteOrder::Big) => f32::from_be_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as f64,
        (4, ByteOrder::Little) => f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]) as f64,
        (_, ByteOrder::Big) => f64::from_be_bytes(bytes[..8].try_into().unwrap_or([0; 8])),
        (_, ByteOrder::Little) => f64::from_le_bytes(bytes[..8].try_into().unwrap_or([0; 8])),
    }
}

/// The number of rows in the data, or where the data stop short.
fn row_count(payload: &[u8], layout: &Layout) -> Result<usize, ReadError> {
    let row_bytes = layout.row_bytes();
    let whole = payload.len() / row_bytes;
    if let Some((rows, line)) = layout.stated_rows {
        if whole < rows {
            return Err(ReadError::Line {
                line,
                message: format!(
                    "the binary data stop at byte {} of the file, in row {} of the {rows} rows the u range states \
                     ({} channels of {} bytes from byte {}): the file is cut short",
                    layout.offset + payload.len(),
                    whole + 1,
                    layout.channels,
                    layout.value_bytes,
                    layout.offset
                ),
            });
        }
        return Ok(rows);
    }
    let tail = &payload[whole * row_bytes..];
    let left = tail.len();
    // The writer's padding is NaN and fills the last 80-byte record and no
    // more: anything else after the whole rows is a row cut short.
    let nan_in = |order| tail.chunks(layout.value_bytes).all(|v| value(v, order).is_nan());
    let padding = left % layout.value_bytes == 0 && left < 80 && (nan_in(ByteOrder::Big) || nan_in(ByteOrder::Little));
    if !padding {
        return Err(ReadError::Option {
            name: "crg",
            value: format!("{} bytes of data", payload.len()),
            reason: format!(
                "the binary data stop at byte {} of the file, {left} bytes into a row of {row_bytes} \
                 ({} channels of {} bytes from byte {}): the file is cut short",
                layout.offset + payload.len(),
                layout.channels,
                layout.value_bytes,
                layout.offset
            ),
        });
    }
    Ok(whole)
}

/// Each row's channel values in one byte order.
fn decode(payload: &[u8], layout: &Layout, rows: usize, order: ByteOrder) -> Vec<Vec<f64>> {
    let row_bytes = layout.row_bytes();
    (0..rows)
        .map(|r| {
            let row = &payload[r * row_bytes..];
            (0..layout.channels)
                .map(|c| value(&row[c * layout.value_bytes..(c + 1) * layout.value_bytes], order))
                .collect()
        })
        .collect()
}

/// The first implausible value's byte offset in the file and the value.
fn first_implausible(rows: &[Vec<f64>], layout: &Layout) -> Option<(usize, f64)> {
    rows.iter().enumerate().find_map(|(r, row)| {
        let c = row.iter().position(|&v| !plausible(v))?;
        Some((layout.offset + r * layout.row_bytes() + c * layout.value_bytes, row[c]))
    })
}

/// The rows of a binary payload (module docs).
pub(super) fn read_binary(payload: &[u8], layout: &Layout) -> Result<BinaryData, ReadError> {
    let rows = row_count(payload, layout)?;
    if rows.saturating_mul(layout.channels) > MAX_SAMPLES {
        return Err(ReadError::TooManySamples {
            samples: rows.saturating_mul(layout.channels),
            limit: MAX_SAMPLES,
        });
    }
    let big = decode(payload, layout, rows, ByteOrder::Big);
    let (mut values, order) = match first_implausible(&big, layout) {
        None => (big, ByteOrder::Big),
        Some((offset, v)) => {
            let little = decode(payload, layout, rows, ByteOrder::Little);
            if first_implausible(&little, layout).is_some() {
                return Err(ReadError::Option {
                    name: "crg",
                    value: format!("byte {offset}"),
                    reason: format!(
                        "the value there reads {v:e} big-endian (as OpenCRG writes), and some value is as \
                         implausible little-endian: these are not {}-byte IEEE numbers of a road",
                        layout.value_bytes
                    ),
                });
            }
            (little, ByteOrder::Little)
        }
    };
    let mut padding_rows = 0;
    if layout.stated_rows.is_none() {
        while values.len() > 1 && values.last().is_some_and(|r| r.iter().all(|v| v.is_nan())) {
            values.pop();
            padding_rows += 1;
        }
    }
    Ok(BinaryData {
        rows: values,
        order,
        padding_rows,
    })
}
