//! The ASCII header of an OpenCRG file, text or binary alike: the
//! `$ROAD_CRG` keys, the `$KD_Definition` block's data format and channels,
//! and where the header ends.

use super::super::reader::truncate;
use super::super::{LengthUnit, ReadError};

/// The `$ROAD_CRG` keys the reader uses.
const USED_KEYS: [&str; 6] = [
    "REFERENCE_LINE_START_U",
    "REFERENCE_LINE_END_U",
    "REFERENCE_LINE_INCREMENT",
    "LONG_SECTION_V_RIGHT",
    "LONG_SECTION_V_LEFT",
    "LONG_SECTION_V_INCREMENT",
];

/// One data channel of the `$KD_Definition` block.
pub(super) struct Channel {
    pub name: String,
    pub unit: Option<LengthUnit>,
    /// Header line it is defined on (from 1).
    pub line: usize,
}

/// How each value of the data is written.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Encoding {
    /// Fixed-width text fields, 80 characters to a record.
    Text { width: usize, per_record: usize },
    /// IEEE 754 values of `bytes` each; a row takes `row_bytes`.
    Binary { bytes: usize, long: bool },
}

/// The data format of `#:` in `$KD_Definition`, four letters read one by
/// one as the reference loader reads them (OpenCRG 1.2, crgLoader.c
/// `decodeDataFormat`; the spec's sample files name them): K(ernel) or
/// L(ong) records, R(eal, 4 bytes) or D(ouble, 8 bytes), B(inary) or
/// F(ormatted text), I(nterchangeable). The spec lists KRBI (its default),
/// KDBI, LRFI and LDFI; the loader takes any combination of the letters.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct DataFormat {
    pub code: String,
    pub encoding: Encoding,
}

impl DataFormat {
    /// The format of a `#:` code, or why it is none.
    pub fn parse(code: &str, line: usize) -> Result<DataFormat, ReadError> {
        let code = code.trim().to_ascii_uppercase();
        let letters: Vec<char> = code.chars().collect();
        let ok = letters.len() == 4
            && matches!(letters[0], 'K' | 'L')
            && matches!(letters[1], 'R' | 'D')
            && matches!(letters[2], 'B' | 'F')
            && letters[3] == 'I';
        if !ok {
            return Err(ReadError::Line {
                line,
                message: format!(
                    "#:{} is no OpenCRG data format (KRBI, KDBI, LRFI, LDFI: K or L records, R or D precision, \
                     B or F for binary or formatted)",
                    truncate(&code, 12)
                ),
            });
        }
        let double = letters[1] == 'D';
        let encoding = match (letters[2], double) {
            ('F', false) => Encoding::Text {
                width: 10,
                per_record: 8,
            },
            ('F', true) => Encoding::Text {
                width: 20,
                per_record: 4,
            },
            (_, double) => Encoding::Binary {
                bytes: if double { 8 } else { 4 },
                long: letters[0] == 'L',
            },
        };
        Ok(DataFormat { code, encoding })
    }
}

/// What the header says.
#[derive(Default)]
pub(super) struct Header {
    pub keys: Vec<(String, f64, usize)>,
    pub format: Option<(String, usize)>,
    pub channels: Vec<Channel>,
    /// Start and increment of the virtual `U:` channel.
    pub virtual_u: Option<(f64, f64)>,
    /// Index of the first line after the `$$$$` separator.
    pub data_start: Option<usize>,
}

impl Header {
    pub fn key(&self, name: &str) -> Option<(f64, usize)> {
        self.keys
            .iter()
            .rev()
            .find(|(k, _, _)| k == name)
            .map(|&(_, v, l)| (v, l))
    }

    /// The data format (`#:` line), the spec's default KRBI when none is
    /// given; texroll read LRFI then, as files without one were text.
    pub fn data_format(&self, binary_payload: bool) -> Result<DataFormat, ReadError> {
        match &self.format {
            Some((code, line)) => DataFormat::parse(code, *line),
            None if binary_payload => DataFormat::parse("KRBI", 0),
            None => DataFormat::parse("LRFI", 0),
        }
    }
}

/// Whether a header's text is an OpenCRG file's: a `$ROAD_CRG` or
/// `$KD_Definition` block before any data.
pub fn is_crg(text: &str) -> bool {
    text.lines().take_while(|l| !l.starts_with("$$$$")).any(|l| {
        let upper = l.trim_start().to_ascii_uppercase();
        upper.starts_with("$ROAD_CRG") || upper.starts_with("$KD_DEFINITION")
    })
}

/// The byte offset just past the `$$$$…` separator line's end of line, where
/// the data start (crgLoader.c `parseFileHeader`; ipl_read.m checks the
/// byte before the data is a line feed). None when no line of the header
/// part starts with `$$$$`, or a byte no header holds (NUL) comes first.
pub fn payload_offset(bytes: &[u8]) -> Option<usize> {
    let mut start = 0;
    while start < bytes.len() {
        let end = bytes[start..].iter().position(|&b| b == b'\n').map(|k| start + k)?;
        let line = &bytes[start..end];
        if line.contains(&0) {
            return None;
        }
        if line.starts_with(b"$$$$") {
            return Some(end + 1);
        }
        start = end + 1;
    }
    None
}

/// The text before an in-line `!` comment.
fn uncommented(line: &str) -> &str {
    line.split('!').next().unwrap_or("").trim_end()
}

pub(super) fn parse_header(lines: &[&str]) -> Result<Header, ReadError> {
    let mut h = Header::default();
    let mut block = String::new();
    for (k, raw) in lines.iter().enumerate() {
        let line_no = k + 1;
        let line = raw.trim_end_matches('\r');
        if line.starts_with("$$$$") {
            h.data_start = Some(k + 1);
            break;
        }
        if line.starts_with('*') || line.starts_with("$!") {
            continue;
        }
        let text = uncommented(line).trim();
        if let Some(name) = text.strip_prefix('$') {
            block = name.trim().to_ascii_uppercase();
            continue;
        }
        match block.as_str() {
            "ROAD_CRG" => road_key(&mut h, text, line_no)?,
            "KD_DEFINITION" => data_definition(&mut h, text, line_no),
            _ => {}
        }
    }
    Ok(h)
}

fn road_key(h: &mut Header, text: &str, line_no: usize) -> Result<(), ReadError> {
    let Some((key, value)) = text.split_once('=') else {
        return Ok(());
    };
    let (key, value) = (key.trim().to_ascii_uppercase(), value.trim());
    match value.parse::<f64>() {
        Ok(v) => h.keys.push((key, v, line_no)),
        // Only the keys texroll uses must be numbers.
        Err(_) if USED_KEYS.contains(&key.as_str()) => {
            return Err(ReadError::Line {
                line: line_no,
                message: format!("{key} = {}: not a number", truncate(value, 24)),
            })
        }
        Err(_) => {}
    }
    Ok(())
}

fn data_definition(h: &mut Header, text: &str, line_no: usize) {
    if let Some(format) = text.strip_prefix("#:") {
        h.format = Some((format.trim().to_ascii_uppercase(), line_no));
    } else if let Some(def) = text.strip_prefix("D:") {
        let (name, unit) = def.rsplit_once(',').unwrap_or((def, ""));
        h.channels.push(Channel {
            name: name.trim().to_ascii_lowercase(),
            unit: LengthUnit::parse(unit),
            line: line_no,
        });
    } else if let Some(def) = text.strip_prefix("U:") {
        // U:reference line u,m,START,INCREMENT
        let parts: Vec<&str> = def.split(',').map(str::trim).collect();
        if let [_, _, start, step, ..] = parts.as_slice() {
            if let (Ok(a), Ok(b)) = (start.parse(), step.parse()) {
                h.virtual_u = Some((a, b));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn format_codes_read_letter_by_letter() {
        let f = |c: &str| DataFormat::parse(c, 7).map(|f| f.encoding);
        assert_eq!(
            f("LRFI").unwrap(),
            Encoding::Text {
                width: 10,
                per_record: 8
            }
        );
        assert_eq!(
            f("ldfi").unwrap(),
            Encoding::Text {
                width: 20,
                per_record: 4
            }
        );
        assert_eq!(f("KRBI").unwrap(), Encoding::Binary { bytes: 4, long: false });
        assert_eq!(f("KDBI").unwrap(), Encoding::Binary { bytes: 8, long: false });
        assert_eq!(f("LDBI").unwrap(), Encoding::Binary { bytes: 8, long: true });
        let err = f("XRBI").unwrap_err().to_string();
        assert!(err.starts_with("line 7: #:XRBI is no OpenCRG data format"), "{err}");
    }

    #[test]
    fn the_payload_starts_after_the_separator_line() {
        let mut bytes = b"$ROAD_CRG\r\nA = 1\r\n$$$$$$$$\r\n".to_vec();
        let header = bytes.len();
        bytes.extend([0x0a, 0, 1, 2]);
        assert_eq!(payload_offset(&bytes), Some(header));
        assert_eq!(payload_offset(b"$ROAD_CRG\n\0$$$$\n"), None);
        assert_eq!(payload_offset(b"$ROAD_CRG\nno separator\n"), None);
    }
}
