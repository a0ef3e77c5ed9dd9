//! Text → raw samples. Accepts the shapes profilometer files come in:
//! two columns (x, z) or one column (z) with a given spacing; comma,
//! semicolon, tab or white-space delimiters; header lines; decimal commas;
//! mm, m or µm; and the CAPTIF/VTI stationary laser profilometer format
//! (metadata block, `*****DATA*****`, then point number, distance, depth).
//! Drop-outs are NaN, empty fields or sentinel values (ISO 13473-1:2019 §7.3
//! calls them readings without a valid height).

use super::{LengthUnit, RawSamples, ReadError, ReadOptions, ReadReport, MAX_SAMPLES};

/// Largest file accepted, in bytes (documented limit: 64 MiB).
pub const MAX_FILE_BYTES: usize = 64 * 1024 * 1024;

/// CAPTIF readings start and end on reference plates standing above the
/// road: heights above this mark a plate (captif-slp `PLATE_THRESHOLD`).
const PLATE_THRESHOLD_M: f64 = 0.030;
/// Margin cut beside a plate edge (captif-slp `PLATE_BUFFER`).
const PLATE_BUFFER_M: f64 = 0.002;

/// Values beyond this magnitude are no measurement in any unit.
const IMPLAUSIBLE_MAGNITUDE: f64 = 1e9;

#[derive(Debug, Clone, Copy, PartialEq)]
enum Delimiter {
    Tab,
    Semicolon,
    Comma,
    Whitespace,
}

impl Delimiter {
    fn name(self) -> &'static str {
        match self {
            Delimiter::Tab => "tab",
            Delimiter::Semicolon => "semicolon",
            Delimiter::Comma => "comma",
            Delimiter::Whitespace => "whitespace",
        }
    }

    fn split(self, line: &str) -> Vec<&str> {
        let fields: Vec<&str> = match self {
            Delimiter::Tab => line.split('\t').map(str::trim).collect(),
            Delimiter::Semicolon => line.split(';').map(str::trim).collect(),
            Delimiter::Comma => line.split(',').map(str::trim).collect(),
            Delimiter::Whitespace => line.split_whitespace().collect(),
        };
        fields
    }
}

/// Which column holds what.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Layout {
    Z,
    XZ,
    IndexXZ,
}

/// A field of a data line.
enum Field {
    Number(f64),
    Missing,
}

fn decode(bytes: &[u8]) -> Result<String, ReadError> {
    if let Some(offset) = bytes
        .iter()
        .position(|&b| b == 0 || (b < 0x20 && !matches!(b, b'\t' | b'\n' | b'\r' | 0x0c)))
    {
        return Err(ReadError::Binary { offset });
    }
    // Profilometer software still writes Latin-1 (µ as 0xB5): fall back to it.
    let text = match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes.iter().map(|&b| b as char).collect(),
    };
    Ok(if text.contains('\r') {
        text.replace("\r\n", "\n").replace('\r', "\n")
    } else {
        text
    })
}

fn is_comment(line: &str) -> bool {
    let t = line.trim_start();
    t.starts_with('#') || t.starts_with('%') || t.starts_with("//")
}

fn parse_field(token: &str, decimal_comma: bool) -> Option<Field> {
    let t = token.trim();
    // Numbers first: they are nearly every field of a file.
    if t.starts_with(|c: char| c.is_ascii_digit() || matches!(c, '-' | '+' | '.')) {
        let parsed = if decimal_comma && t.contains(',') {
            t.replace(',', ".").parse::<f64>()
        } else {
            t.parse::<f64>()
        };
        // Rust accepts "inf" and "infinity"; no instrument writes them as heights.
        if let Some(v) = parsed.ok().filter(|v| v.is_finite()) {
            return Some(Field::Number(v));
        }
    }
    let lower = t.to_ascii_lowercase();
    matches!(
        lower.as_str(),
        "" | "nan" | "-nan" | "na" | "n/a" | "-" | "--" | "null" | "none" | "?"
    )
    .then_some(Field::Missing)
}

/// True when every field of the line parses as a number or a drop-out token
/// and at least one is a number.
fn is_data_line(line: &str, delim: Delimiter, decimal_comma: bool) -> bool {
    let fields = delim.split(line);
    let mut numbers = 0;
    for f in &fields {
        match parse_field(f, decimal_comma) {
            Some(Field::Number(_)) => numbers += 1,
            Some(Field::Missing) => {}
            None => return false,
        }
    }
    numbers > 0
}

fn looks_numeric_start(line: &str) -> bool {
    line.trim_start()
        .chars()
        .next()
        .is_some_and(|c| c.is_ascii_digit() || matches!(c, '-' | '+' | '.'))
}

/// Decides the delimiter and decimal separator from lines that start like numbers.
fn detect_format(lines: &[&str], forced_decimal_comma: Option<bool>) -> (Delimiter, bool) {
    let sample: Vec<&str> = lines
        .iter()
        .copied()
        .filter(|l| !is_comment(l) && looks_numeric_start(l))
        .take(200)
        .collect();
    let any = |c: char| sample.iter().any(|l| l.contains(c));
    let delim = if any('\t') {
        Delimiter::Tab
    } else if any(';') {
        Delimiter::Semicolon
    } else if any(',') {
        // "1,25 3,50" is white-space delimited with decimal commas; "1.25,3.50"
        // and "1,3" are comma delimited.
        let decimal_commas = sample.iter().all(|l| {
            let tokens: Vec<&str> = l.split_whitespace().collect();
            tokens.len() >= 2 && tokens.iter().all(|t| t.matches(',').count() <= 1)
        });
        if decimal_commas && !any('.') {
            return (Delimiter::Whitespace, forced_decimal_comma.unwrap_or(true));
        }
        Delimiter::Comma
    } else {
        Delimiter::Whitespace
    };
    let decimal_comma = forced_decimal_comma.unwrap_or(delim != Delimiter::Comma && any(',') && !any('.'));
    (delim, decimal_comma)
}

/// Units named in header text, e.g. `Distance (mm)` or `z [µm]`. The
/// column header stands next to the data, so the search runs upwards from
/// it (a metadata line such as `Start Pos (m)` must not decide).
fn units_from_header(header: &[&str]) -> Option<LengthUnit> {
    for line in header.iter().rev() {
        let lower = line.to_lowercase();
        for (open, close) in [('(', ')'), ('[', ']')] {
            let mut rest = lower.as_str();
            while let Some(start) = rest.find(open) {
                let after = &rest[start + open.len_utf8()..];
                let Some(end) = after.find(close) else { break };
                if let Some(unit) = LengthUnit::parse(&after[..end]) {
                    return Some(unit);
                }
                rest = &after[end..];
            }
        }
        if let Some(pos) = lower.find("unit") {
            let tail = lower[pos..].split([':', '=']).nth(1).unwrap_or("");
            if let Some(unit) = tail.split_whitespace().next().and_then(LengthUnit::parse) {
                return Some(unit);
            }
        }
    }
    None
}

fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

/// Units from magnitudes when no header names them. The x step is the
/// strongest clue (profilometers sample at 0.01-5 mm); heights decide for
/// one-column files (texture spans 0.1-100 mm).
fn units_from_magnitudes(x: Option<&[f64]>, z: &[f64]) -> (LengthUnit, String) {
    if let Some(x) = x {
        let steps: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let h = median(steps);
        let unit = if h < 0.005 {
            LengthUnit::M
        } else if h <= 5.0 {
            LengthUnit::Mm
        } else {
            LengthUnit::Um
        };
        return (unit, format!("detected from the median x step {h}"));
    }
    let mut finite: Vec<f64> = z.iter().copied().filter(|v| v.is_finite()).collect();
    finite.sort_by(f64::total_cmp);
    let range = if finite.is_empty() {
        0.0
    } else {
        let p = |q: f64| finite[((finite.len() - 1) as f64 * q) as usize];
        p(0.99) - p(0.01)
    };
    let unit = if range < 0.1 {
        LengthUnit::M
    } else if range <= 100.0 {
        LengthUnit::Mm
    } else {
        LengthUnit::Um
    };
    (
        unit,
        format!("detected from the height range {range:.4} (1st-99th percentile)"),
    )
}

struct Table {
    x: Vec<f64>,
    z: Vec<f64>,
    lines: Vec<usize>,
    layout: Layout,
}

fn layout_for(columns: usize, first_fields: &[f64]) -> Result<Layout, String> {
    match columns {
        1 => Ok(Layout::Z),
        2 => Ok(Layout::XZ),
        3 if first_fields.first().is_some_and(|v| v.fract() == 0.0) => Ok(Layout::IndexXZ),
        3 => Err("three columns must be (point number, x, z)".into()),
        n => Err(format!("{n} columns: expected (x, z), (z) or (point number, x, z)")),
    }
}

fn read_table(
    lines: &[&str],
    first_line_no: usize,
    delim: Delimiter,
    decimal_comma: bool,
    sentinels: &[f64],
    captif: bool,
) -> Result<Table, ReadError> {
    let mut table = Table {
        x: Vec::new(),
        z: Vec::new(),
        lines: Vec::new(),
        layout: Layout::Z,
    };
    let mut columns = 0usize;
    let mut pending_blank_dropouts = 0usize;
    for (k, raw) in lines.iter().enumerate() {
        let line_no = first_line_no + k;
        if is_comment(raw) {
            continue;
        }
        let line_err = |message: String| ReadError::Line { line: line_no, message };
        if raw.trim().is_empty() {
            // In a one-column file an empty line is a missing reading; at the
            // end of the file it is only the last newline.
            if table.layout == Layout::Z && columns == 1 {
                pending_blank_dropouts += 1;
            }
            continue;
        }
        let mut fields = delim.split(raw);
        if columns == 0 {
            while fields.len() > 1 && fields.last().is_some_and(|f| f.is_empty()) {
                fields.pop();
            }
            let nums: Vec<f64> = fields
                .iter()
                .map(|f| match parse_field(f, decimal_comma) {
                    Some(Field::Number(v)) => v,
                    _ => f64::NAN,
                })
                .collect();
            columns = fields.len();
            table.layout = if captif {
                if columns != 3 {
                    return Err(line_err(format!(
                        "the CAPTIF format has 3 columns (point, distance, depth); found {columns}"
                    )));
                }
                Layout::IndexXZ
            } else {
                layout_for(columns, &nums).map_err(line_err)?
            };
        }
        while fields.len() > columns && fields.last().is_some_and(|f| f.is_empty()) {
            fields.pop();
        }
        if fields.len() != columns {
            return Err(line_err(format!(
                "expected {columns} column(s) like the first data line, found {}",
                fields.len()
            )));
        }
        let mut values = Vec::with_capacity(columns);
        for (c, f) in fields.iter().enumerate() {
            match parse_field(f, decimal_comma) {
                Some(Field::Number(v)) if v.abs() > IMPLAUSIBLE_MAGNITUDE => {
                    return Err(line_err(format!("column {}: {v} is not a plausible length", c + 1)))
                }
                Some(Field::Number(v)) => values.push(v),
                Some(Field::Missing) => values.push(f64::NAN),
                None => {
                    return Err(line_err(format!(
                        "column {}: `{}` is not a number",
                        c + 1,
                        truncate(f, 40)
                    )))
                }
            }
        }
        let (x, z) = match table.layout {
            Layout::Z => (f64::NAN, values[0]),
            Layout::XZ => (values[0], values[1]),
            Layout::IndexXZ => (values[1], values[2]),
        };
        if table.layout != Layout::Z && x.is_nan() {
            return Err(line_err("the distance (x) is missing".into()));
        }
        for _ in 0..pending_blank_dropouts {
            table.x.push(f64::NAN);
            table.z.push(f64::NAN);
            table.lines.push(line_no);
        }
        pending_blank_dropouts = 0;
        let z = if sentinels.contains(&z) { f64::NAN } else { z };
        table.x.push(x);
        table.z.push(z);
        table.lines.push(line_no);
        if table.z.len() > MAX_SAMPLES {
            return Err(ReadError::TooManySamples {
                samples: table.z.len(),
                limit: MAX_SAMPLES,
            });
        }
    }
    Ok(table)
}

fn truncate(s: &str, n: usize) -> String {
    if s.chars().count() <= n {
        s.to_string()
    } else {
        let head: String = s.chars().take(n).collect();
        format!("{head}…")
    }
}

/// The (start, end) x of the road between the reference plates: the last
/// plate edge in the first half plus a margin, the first in the second half
/// minus the margin. Drop-outs take the height before them, so that they do
/// not count as edges.
fn road_between_plates(x: &[f64], z: &[f64]) -> Option<(f64, f64)> {
    let mut last = f64::NAN;
    let plate: Vec<bool> = z
        .iter()
        .map(|&v| {
            if !v.is_nan() {
                last = v;
            }
            last > PLATE_THRESHOLD_M
        })
        .collect();
    if !plate.iter().any(|&p| p) {
        return None;
    }
    let mid = x.len().div_ceil(2);
    let edge = |i: &usize| plate[*i] != plate[*i - 1];
    let start = (1..mid).rev().find(edge).map(|i| x[i] + PLATE_BUFFER_M);
    let end = (mid.max(1)..x.len()).find(edge).map(|i| x[i] - PLATE_BUFFER_M);
    let start = start.unwrap_or(x[0]);
    let end = end.unwrap_or(x[x.len() - 1] + 1.0);
    (end > start).then_some((start, end))
}

/// Parses the bytes of a profile file into raw samples in metres.
pub(crate) fn parse(bytes: &[u8], options: &ReadOptions) -> Result<RawSamples, ReadError> {
    if bytes.len() > MAX_FILE_BYTES {
        return Err(ReadError::TooLarge {
            size: bytes.len(),
            limit: MAX_FILE_BYTES,
        });
    }
    if bytes.iter().all(|b| b.is_ascii_whitespace()) {
        return Err(ReadError::Empty);
    }
    let text = decode(bytes)?;
    let lines: Vec<&str> = text.split('\n').collect();

    let marker = lines.iter().position(|l| l.trim_start().starts_with("*****DATA"));
    let (format, data_start, metadata) = match marker {
        Some(m) => {
            let meta = lines[..m]
                .iter()
                .filter_map(|l| {
                    let mut parts = l.split('\t').map(str::trim).filter(|p| !p.is_empty());
                    let key = parts.next()?;
                    Some((key.to_string(), parts.collect::<Vec<_>>().join(" ")))
                })
                .collect();
            ("captif-slp", m + 1, meta)
        }
        None => ("", 0, Vec::new()),
    };

    let body = &lines[data_start..];
    let (delim, decimal_comma) = detect_format(body, None);
    let first_data = body
        .iter()
        .position(|l| !is_comment(l) && is_data_line(l, delim, decimal_comma))
        .ok_or(ReadError::NoData)?;
    let header: Vec<&str> = lines[..data_start + first_data].to_vec();
    let mut table = read_table(
        &body[first_data..],
        data_start + first_data + 1,
        delim,
        decimal_comma,
        &options.sentinels,
        marker.is_some(),
    )?;
    if table.z.is_empty() {
        return Err(ReadError::NoData);
    }

    let has_x = table.layout != Layout::Z;
    let (units, units_source) = match options.units {
        Some(u) => (u, "given".to_string()),
        None => match units_from_header(&header) {
            Some(u) => (u, "named in the file header".to_string()),
            None => units_from_magnitudes(has_x.then_some(table.x.as_slice()), &table.z),
        },
    };
    let per_m = units.per_m();
    let x_m: Vec<f64> = if has_x {
        table.x.iter().map(|x| x / per_m).collect()
    } else {
        let spacing_mm = options.spacing_mm.ok_or(ReadError::SpacingNeeded)?;
        if !(spacing_mm.is_finite() && spacing_mm > 0.0 && spacing_mm <= 100.0) {
            return Err(ReadError::Option {
                name: "spacing_mm",
                value: spacing_mm.to_string(),
                reason: "must be a number above 0 and at most 100 mm".into(),
            });
        }
        (0..table.z.len()).map(|i| i as f64 * spacing_mm / 1e3).collect()
    };
    let mut z_m: Vec<f64> = table.z.iter().map(|z| z / per_m).collect();
    let mut x_m = x_m;
    let mut plates_trimmed_mm = None;
    if marker.is_some() && options.trim_plates && has_x {
        if let Some((start, end)) = road_between_plates(&x_m, &z_m) {
            let keep: Vec<usize> = (0..x_m.len()).filter(|&i| x_m[i] >= start && x_m[i] < end).collect();
            x_m = keep.iter().map(|&i| x_m[i]).collect();
            z_m = keep.iter().map(|&i| z_m[i]).collect();
            let kept_lines: Vec<usize> = keep.iter().map(|&i| table.lines[i]).collect();
            let kept_x: Vec<f64> = keep.iter().map(|&i| table.x[i]).collect();
            table.lines = kept_lines;
            table.x = kept_x;
            plates_trimmed_mm = Some((start * 1e3, end * 1e3));
        }
    }

    for i in 1..x_m.len() {
        if x_m[i] <= x_m[i - 1] {
            return Err(ReadError::Line {
                line: table.lines[i],
                message: format!(
                    "x = {} does not increase (previous x = {} on line {})",
                    table.x[i],
                    table.x[i - 1],
                    table.lines[i - 1]
                ),
            });
        }
    }

    let format = if !format.is_empty() {
        format.to_string()
    } else if has_x {
        "two-column".to_string()
    } else {
        "one-column".to_string()
    };
    let native_spacing_mm = if x_m.len() > 1 {
        (x_m[x_m.len() - 1] - x_m[0]) / (x_m.len() - 1) as f64 * 1e3
    } else {
        f64::NAN
    };
    let report = ReadReport {
        format,
        delimiter: delim.name().into(),
        decimal_comma,
        header_lines: header.len(),
        units,
        units_source,
        rows: table.z.len(),
        dropout_points: 0,
        gap_points: 0,
        native_spacing_mm,
        resampled: false,
        plates_trimmed_mm,
        metadata,
    };
    Ok(RawSamples { x_m, z_m, report })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn opts() -> ReadOptions {
        ReadOptions::default()
    }

    #[test]
    fn decimal_commas_with_semicolons() {
        let raw = parse(b"x;z\n0,0;1,5\n0,5;2,5\n", &opts()).unwrap();
        assert_eq!(raw.report.delimiter, "semicolon");
        assert!(raw.report.decimal_comma);
        assert_eq!(raw.z_m, vec![1.5e-3, 2.5e-3]);
    }

    #[test]
    fn decimal_commas_with_spaces() {
        let raw = parse(b"0,0 1,5\n0,5 2,5\n", &opts()).unwrap();
        assert_eq!(raw.report.delimiter, "whitespace");
        assert_eq!(raw.x_m, vec![0.0, 0.5e-3]);
    }

    #[test]
    fn units_from_header_brackets() {
        let raw = parse("x [µm]\tz [µm]\n0\t10\n500\t20\n".as_bytes(), &opts()).unwrap();
        assert_eq!(raw.report.units, LengthUnit::Um);
        assert_eq!(raw.z_m, vec![10e-6, 20e-6]);
    }

    #[test]
    fn sentinel_and_nan_are_dropouts() {
        let raw = parse(b"0 1\n1 -9999\n2 NaN\n3 \n", &opts());
        // "3 " has one field: a column-count error names the line.
        assert!(matches!(raw, Err(ReadError::Line { line: 4, .. })));
        let raw = parse(b"0,1\n1,-9999\n2,NaN\n3,\n4,2\n", &opts()).unwrap();
        assert_eq!(raw.z_m.iter().filter(|z| z.is_nan()).count(), 3);
    }

    #[test]
    fn bad_number_names_line_and_column() {
        let err = parse(b"0 1\n1 2\n2 abc\n", &opts()).unwrap_err();
        assert_eq!(err.to_string(), "line 3: column 2: `abc` is not a number");
    }

    #[test]
    fn non_increasing_x_names_line() {
        let err = parse(b"0 1\n1 2\n1 3\n", &opts()).unwrap_err();
        assert!(err.to_string().starts_with("line 3: x = 1 does not increase"));
    }

    #[test]
    fn one_column_needs_spacing() {
        assert_eq!(parse(b"1.0\n2.0\n", &opts()).unwrap_err(), ReadError::SpacingNeeded);
        let o = ReadOptions {
            spacing_mm: Some(0.5),
            ..opts()
        };
        let raw = parse(b"1.0\n\n2.0\n", &o).unwrap();
        assert_eq!(raw.z_m.len(), 3);
        assert!(raw.z_m[1].is_nan());
    }

    #[test]
    fn binary_is_refused() {
        assert!(matches!(
            parse(b"0 1\n\x00\x01", &opts()),
            Err(ReadError::Binary { offset: 4 })
        ));
    }
}
