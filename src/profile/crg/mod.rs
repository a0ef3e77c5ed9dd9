//! OpenCRG road surfaces (ASAM OpenCRG 1.2), text and binary → [`Surface`].
//!
//! An OpenCRG file is an ASCII header of named blocks and then the data:
//!
//! - `$ROAD_CRG`: the reference line's start, end and increment in u (along
//!   the road, m) and, where the long sections are not named one by one,
//!   their lateral positions v from `LONG_SECTION_V_RIGHT` to
//!   `LONG_SECTION_V_LEFT` by `LONG_SECTION_V_INCREMENT` (v positive to the
//!   left);
//! - `$KD_Definition`: the data format (`#:KRBI`, the default, and `#:KDBI`:
//!   binary, [`binary`]; `#:LRFI` and `#:LDFI`: text, [`ascii`]; the
//!   letters in [`header::DataFormat`]) and one `D:` line per channel, in
//!   column order. Channels named `long section …` (`long section at v =
//!   -1.250,m` names its v) are the heights; the reference line's heading
//!   (`reference line phi,rad`), slope and banking are geometry of the
//!   road's course, not texture: read, reported, not applied;
//! - after the `$$$$…` separator line, the data: one row of all channels
//!   per u.
//!
//! Comments are lines starting with `*` (or `$!`) and anything after `!`.
//! texroll reads the surface in the road's own coordinates (u, v): u is x
//! along the driving direction and v is y across, whatever the reference
//! line's course in the plane. Long sections at uneven v are interpolated
//! onto a regular lateral grid at their smallest spacing.

mod ascii;
mod binary;
mod header;

pub use header::is_crg;

use super::reader::{decode, first_binary_byte};
use super::surface::{finish, onto_regular_lines, Surface, SurfaceReport};
use super::{LengthUnit, ReadError, ReadOptions};
use header::{parse_header, Encoding, Header};

/// How far into a file its OpenCRG header is looked for: headers are a few
/// hundred short lines, and a large text profile is then not decoded a
/// second time only to be told it is none.
const HEADER_SEARCH_BYTES: usize = 1 << 20;

/// Whether bytes hold an OpenCRG file, text or binary: its header (up to the
/// separator line, else the file's first MiB) is text with a `$ROAD_CRG` or
/// `$KD_Definition` block.
pub fn is_crg_file(bytes: &[u8]) -> bool {
    let head = &bytes[..bytes.len().min(HEADER_SEARCH_BYTES)];
    let end = header::payload_offset(head).unwrap_or(head.len());
    decode(&head[..end]).is_ok_and(|text| is_crg(&text))
}

/// The lateral position v of a long section its name states
/// (`long section at v = -1.250`), m.
fn stated_v(name: &str) -> Option<f64> {
    let at = name
        .find("v =")
        .map(|i| i + 3)
        .or_else(|| name.find("v=").map(|i| i + 2))?;
    let number: String = name[at..]
        .trim_start()
        .chars()
        .take_while(|c| c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        .collect();
    number.parse().ok()
}

fn option_error(name: &'static str, value: String, reason: &str) -> ReadError {
    ReadError::Option {
        name,
        value,
        reason: reason.into(),
    }
}

/// The channel values row by row (NaN where missing), from the text
/// records or the binary data (which start at `payload_offset`, just past
/// the separator line), and notes on how they were read.
fn data_rows(
    bytes: &[u8],
    payload_offset: Option<usize>,
    h_text: &Header,
    format: &header::DataFormat,
) -> Result<(Vec<Vec<f64>>, Vec<String>), ReadError> {
    let channels = h_text.channels.len();
    match format.encoding {
        Encoding::Text { width, per_record } => {
            let text = decode(bytes)?;
            let lines: Vec<&str> = text.split('\n').collect();
            let start = h_text.data_start.unwrap_or(lines.len());
            Ok((
                ascii::parse_records(&lines, start, width, per_record, channels)?,
                Vec::new(),
            ))
        }
        Encoding::Binary {
            bytes: value_bytes,
            long,
        } => {
            let offset = payload_offset.unwrap_or(bytes.len());
            let layout = binary::Layout {
                value_bytes,
                long,
                channels,
                stated_rows: stated_rows(h_text)?,
                offset,
            };
            let data = binary::read_binary(&bytes[offset..], &layout)?;
            let mut notes = Vec::new();
            if data.order == binary::ByteOrder::Little {
                notes.push(
                    "the binary values are little-endian, against OpenCRG's big-endian rule: read so, as every value \
                     is a plausible number only that way"
                        .to_string(),
                );
            }
            if data.padding_rows > 0 {
                notes.push(format!(
                    "{} trailing rows of NaN only taken as the writer's padding",
                    data.padding_rows
                ));
            }
            Ok((data.rows, notes))
        }
    }
}

/// The rows the header's u range states (start, end, increment), with the
/// line that states the end.
fn stated_rows(h: &Header) -> Result<Option<(usize, usize)>, ReadError> {
    let increment = h
        .key("REFERENCE_LINE_INCREMENT")
        .map(|(v, _)| v)
        .or(h.virtual_u.map(|(_, s)| s));
    let (Some((start, _)), Some((end, line)), Some(dx)) = (
        h.key("REFERENCE_LINE_START_U"),
        h.key("REFERENCE_LINE_END_U"),
        increment,
    ) else {
        return Ok(None);
    };
    let rows = ((end - start) / dx).round();
    if !(0.0..1e9).contains(&rows) {
        return Err(ReadError::Line {
            line,
            message: format!("u from {start} to {end} m by {dx} m is no range of rows"),
        });
    }
    Ok(Some((rows as usize + 1, line)))
}

/// Reads an OpenCRG file, text or binary (module docs).
pub fn read_crg(bytes: &[u8], options: &ReadOptions) -> Result<Surface, ReadError> {
    let header_end = header::payload_offset(bytes);
    let header_text = decode(&bytes[..header_end.unwrap_or(bytes.len())])?;
    let lines: Vec<&str> = header_text.split('\n').collect();
    let h = parse_header(&lines)?;
    let format = h.data_format(header_end.is_some_and(|end| first_binary_byte(&bytes[end..]).is_some()))?;
    let data_start = h.data_start.ok_or_else(|| {
        option_error(
            "crg",
            "no data".into(),
            "an OpenCRG file's data follow a separator line of $ signs ($$$$…), which this file lacks",
        )
    })?;
    let sections = long_sections(&h)?;
    let (rows, mut notes) = data_rows(bytes, header_end, &h, &format)?;
    let nx = rows.len();
    if nx < 2 {
        return Err(option_error(
            "crg",
            format!("{nx} rows"),
            "an OpenCRG surface needs two rows of data at least",
        ));
    }
    let u_channel = h.channels.iter().position(|c| c.name == "reference line u");
    let dx = spacing_along_u(&h, &rows, u_channel)?;
    check_row_count(&h, dx, nx)?;
    let v = lateral_positions(&h, &sections)?;
    notes.extend(course_notes(&h, &rows, &sections, u_channel));
    // Heights in each section's own unit (m when none is given).
    let z_units = options.z_units.or(options.units);
    let lines_m: Vec<Vec<f64>> = sections
        .iter()
        .map(|&c| {
            let unit = z_units.or(h.channels[c].unit).unwrap_or(LengthUnit::M);
            rows.iter().map(|r| r[c] / unit.per_m()).collect()
        })
        .collect();
    let (dy, y0, z, resampled) = onto_regular_lines(&v, &lines_m, nx)?;
    if resampled {
        notes.push(format!(
            "{} long sections at uneven v interpolated onto {} lines {:.3} mm apart",
            v.len(),
            z.len() / nx,
            dy * 1e3
        ));
    }
    let report = report_of(&h, &format, &sections, z_units, data_start, nx, notes);
    let ny = z.len() / nx;
    finish(nx, ny, dx, dy, y0, z, report)
}

/// The channels that are long sections: two at least.
fn long_sections(h: &Header) -> Result<Vec<usize>, ReadError> {
    if h.channels.is_empty() {
        return Err(option_error(
            "crg",
            "no channels".into(),
            "the $KD_Definition block defines no data channel (D: lines)",
        ));
    }
    let sections: Vec<usize> = (0..h.channels.len())
        .filter(|&c| h.channels[c].name.starts_with("long section"))
        .collect();
    if sections.len() < 2 {
        return Err(option_error(
            "crg",
            format!("{} long sections", sections.len()),
            "an area scan needs two long sections (D:long section …) at least",
        ));
    }
    Ok(sections)
}

/// Spacing along u, m: the reference line's increment, else the virtual
/// channel's, else the explicit u channel's (which must be uniform).
fn spacing_along_u(h: &Header, rows: &[Vec<f64>], u_channel: Option<usize>) -> Result<f64, ReadError> {
    let dx = match (h.key("REFERENCE_LINE_INCREMENT"), h.virtual_u, u_channel) {
        (Some((v, _)), _, _) => v,
        (None, Some((_, step)), _) => step,
        (None, None, Some(c)) => uniform_step(&rows.iter().map(|r| r[c]).collect::<Vec<_>>())?,
        _ => {
            return Err(option_error(
                "crg",
                "no increment".into(),
                "the file states no REFERENCE_LINE_INCREMENT (in $ROAD_CRG) and no reference line u",
            ))
        }
    };
    if !(dx.is_finite() && dx > 0.0) {
        return Err(option_error(
            "crg",
            format!("increment {dx}"),
            "REFERENCE_LINE_INCREMENT must be a positive length in m",
        ));
    }
    Ok(dx)
}

/// The rows the u range states against the rows the data hold.
fn check_row_count(h: &Header, dx: f64, nx: usize) -> Result<(), ReadError> {
    if let (Some((start, _)), Some((end, line))) = (h.key("REFERENCE_LINE_START_U"), h.key("REFERENCE_LINE_END_U")) {
        let expected = ((end - start) / dx).round() as i64 + 1;
        if expected != nx as i64 {
            return Err(ReadError::Line {
                line,
                message: format!(
                    "u runs from {start} to {end} m by {dx} m, {expected} rows, but the data have {nx} rows"
                ),
            });
        }
    }
    Ok(())
}

/// What the file says of the road's course, which texroll reads and does
/// not apply: the reference line's u range and heading (the `reference line
/// phi` channel, whose first row the loader takes from
/// REFERENCE_LINE_START_PHI, crgLoader.c `readData`), and any other
/// geometry channel.
fn course_notes(h: &Header, rows: &[Vec<f64>], sections: &[usize], u_channel: Option<usize>) -> Vec<String> {
    let mut notes = Vec::new();
    let phi = h.channels.iter().position(|c| c.name == "reference line phi");
    if let Some(c) = phi {
        let start = h.key("REFERENCE_LINE_START_PHI").map(|(v, _)| v).unwrap_or(rows[0][c]);
        let headings = std::iter::once(start).chain(rows[1..].iter().map(|r| r[c]));
        let (lo, hi) = headings
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if lo.is_finite() {
            notes.push(format!(
                "the reference line's heading runs from {lo:.4} to {hi:.4} rad: the road's course, read and not \
                 applied (texroll rolls along u)"
            ));
        }
    }
    let geometry: Vec<&str> = h
        .channels
        .iter()
        .enumerate()
        .filter(|(c, ch)| {
            !sections.contains(c) && Some(*c) != u_channel && Some(*c) != phi && ch.name.starts_with("reference line")
        })
        .map(|(_, ch)| ch.name.as_str())
        .collect();
    if !geometry.is_empty() {
        notes.push(format!(
            "not applied, being the road's course and not its texture: {}",
            geometry.join(", ")
        ));
    }
    notes
}

fn report_of(
    h: &Header,
    format: &header::DataFormat,
    sections: &[usize],
    z_units: Option<LengthUnit>,
    data_start: usize,
    rows: usize,
    notes: Vec<String>,
) -> SurfaceReport {
    let first_unit = h.channels[sections[0]].unit;
    let delimiter = match format.encoding {
        Encoding::Text { width, .. } => format!("fixed-width, {width}-character"),
        Encoding::Binary { bytes, .. } => format!("binary, {bytes}-byte IEEE 754"),
    };
    SurfaceReport {
        format: format!("OpenCRG {}", format.code),
        delimiter,
        decimal_comma: false,
        header_lines: data_start,
        x_units: LengthUnit::M,
        x_units_source: "OpenCRG (u and v in m)".into(),
        z_units: z_units.or(first_unit).unwrap_or(LengthUnit::M),
        z_units_source: if z_units.is_some() {
            "given as an option".into()
        } else {
            format!(
                "the D: line of the long sections (line {})",
                h.channels[sections[0]].line
            )
        },
        rows,
        dropout_points: 0,
        empty_lines: 0,
        notes,
    }
}

/// The step of an explicit, uniform u channel, m.
fn uniform_step(u: &[f64]) -> Result<f64, ReadError> {
    let step = (u[u.len() - 1] - u[0]) / (u.len() - 1).max(1) as f64;
    let uneven = u.windows(2).any(|w| ((w[1] - w[0]) - step).abs() > 1e-3 * step.abs());
    if uneven || step.is_nan() || step <= 0.0 {
        return Err(option_error(
            "crg",
            "reference line u".into(),
            "the reference line's u must rise in equal steps",
        ));
    }
    Ok(step)
}

/// Lateral position of each long section, m: the one its name states, else
/// from LONG_SECTION_V_RIGHT by LONG_SECTION_V_INCREMENT.
fn lateral_positions(h: &Header, sections: &[usize]) -> Result<Vec<f64>, ReadError> {
    let right = h.key("LONG_SECTION_V_RIGHT").map(|(v, _)| v);
    let step = h.key("LONG_SECTION_V_INCREMENT").map(|(v, _)| v).or_else(|| {
        let left = h.key("LONG_SECTION_V_LEFT")?.0;
        Some((left - right?) / (sections.len() - 1) as f64)
    });
    sections
        .iter()
        .enumerate()
        .map(|(k, &c)| {
            stated_v(&h.channels[c].name)
                .or_else(|| Some(right? + k as f64 * step?))
                .ok_or_else(|| ReadError::Line {
                    line: h.channels[c].line,
                    message: "this long section's v is neither in its name (`long section at v = …`) nor given by \
                              LONG_SECTION_V_RIGHT and LONG_SECTION_V_INCREMENT"
                        .into(),
                })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An LRFI file of our own: `channels` is the D: block, `rows` the data
    /// rows, each wrapped at 8 fields a record.
    fn lrfi(road: &str, channels: &[&str], rows: &[Vec<Option<f64>>]) -> String {
        let mut s = String::from("$CT\ntexroll test surface\n$ROAD_CRG\n");
        s += road;
        s += "$!****\n$KD_Definition\n#:LRFI\nU:reference line u,m,0,0.0005\n";
        for c in channels {
            s += &format!("D:{c}\n");
        }
        s += "$$$$$$$$10$$$$$$$$20$$$$$$$$30$$$$$$$$40$$$$$$$$50$$$$$$$$60$$$$$$$$70$$$$$$$$80\n";
        for row in rows {
            for record in row.chunks(8) {
                for v in record {
                    s += &match v {
                        Some(v) => format!("{v:10.7}"),
                        None => " *missing*".into(),
                    };
                }
                s += "\n";
            }
        }
        s
    }

    /// The egg box z = A sin(kx) sin(ky) on 5 long sections 10 mm apart,
    /// with a heading channel in front, so that each row wraps.
    fn egg_box(explicit_v: Option<&[f64]>) -> (String, Vec<f64>) {
        let v: Vec<f64> =
            explicit_v.map_or_else(|| (0..8).map(|j| -0.035 + 0.01 * j as f64).collect(), <[f64]>::to_vec);
        let names: Vec<String> = v
            .iter()
            .enumerate()
            .map(|(j, vj)| {
                if explicit_v.is_some() {
                    format!("long section at v = {vj:.4},m")
                } else {
                    format!("long section {},m", j + 1)
                }
            })
            .collect();
        let mut channels = vec!["reference line phi,rad"];
        channels.extend(names.iter().map(String::as_str));
        let z = |x: f64, y: f64| {
            0.002 * (x * std::f64::consts::TAU / 0.02).sin() * (y * std::f64::consts::TAU / 0.08).sin()
        };
        let rows: Vec<Vec<Option<f64>>> = (0..401)
            .map(|i| {
                let x = i as f64 * 0.0005;
                let mut row = vec![Some(0.0)];
                row.extend(v.iter().map(|&y| if i == 17 && y > 0.0 { None } else { Some(z(x, y)) }));
                row
            })
            .collect();
        let road = "REFERENCE_LINE_START_U = 0.0\nREFERENCE_LINE_END_U = 0.2\nREFERENCE_LINE_INCREMENT = 0.0005\n\
                    LONG_SECTION_V_RIGHT = -0.035\nLONG_SECTION_V_LEFT = 0.035\nLONG_SECTION_V_INCREMENT = 0.01  ! 10 mm\n";
        (lrfi(road, &channels, &rows), v)
    }

    #[test]
    fn an_lrfi_file_reads_onto_its_grid() {
        let (text, v) = egg_box(None);
        assert!(is_crg(&text));
        let s = read_crg(text.as_bytes(), &ReadOptions::default()).unwrap();
        assert_eq!((s.nx, s.ny), (401, 8));
        assert!((s.spacing_x_m - 0.0005).abs() < 1e-15 && (s.spacing_y_m - 0.01).abs() < 1e-12);
        assert!((s.y0_m + 0.035).abs() < 1e-12);
        // Fields hold 7 decimals of a metre: 0.05 µm.
        let (ix, iy) = (33, 6);
        let expect = 0.002
            * (ix as f64 * 0.0005 * std::f64::consts::TAU / 0.02).sin()
            * (v[iy] * std::f64::consts::TAU / 0.08).sin();
        assert!(
            (s.heights_m[iy * 401 + ix] - expect).abs() < 1e-7,
            "{}",
            s.heights_m[iy * 401 + ix]
        );
        // Four sections at v > 0 miss row 17.
        assert_eq!(s.report.dropout_points, 4);
        assert!(
            s.report.notes[0].contains("heading runs from 0.0000 to 0.0000 rad"),
            "{:?}",
            s.report.notes
        );
        assert_eq!(s.report.format, "OpenCRG LRFI");
    }

    #[test]
    fn long_sections_at_uneven_v_are_interpolated_across() {
        let v = [-0.02, -0.01, 0.0, 0.02];
        let (text, _) = egg_box(Some(&v));
        let s = read_crg(text.as_bytes(), &ReadOptions::default()).unwrap();
        assert_eq!(s.ny, 5);
        assert!(
            s.report.notes.iter().any(|n| n.contains("interpolated onto 5 lines")),
            "{:?}",
            s.report.notes
        );
        // Row 17 misses its reading at v = 0.02 only: the grid line on v = 0
        // keeps its own reading, and only the interpolated v = 0.01 and
        // the measured v = 0.02 are drop-outs there.
        assert_eq!(s.report.dropout_points, 2);
        assert!(!s.dropout[2 * 401 + 17] && s.dropout[3 * 401 + 17] && s.dropout[4 * 401 + 17]);
        // The line at v = 0.01 is the mean of those at 0 and 0.02.
        let mean = (s.heights_m[2 * 401 + 40] + s.heights_m[4 * 401 + 40]) / 2.0;
        assert!((s.heights_m[3 * 401 + 40] - mean).abs() < 1e-15);
    }

    #[test]
    fn bad_files_get_messages_that_name_the_line() {
        let (text, _) = egg_box(None);
        // Text under a binary format code: its bytes are no road's numbers.
        let binary = text.replace("#:LRFI", "#:KRBI");
        let err = read_crg(binary.as_bytes(), &ReadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("are not 4-byte IEEE numbers of a road"), "{err}");
        let short = text.replace("REFERENCE_LINE_END_U = 0.2", "REFERENCE_LINE_END_U = 0.3");
        let err = read_crg(short.as_bytes(), &ReadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("but the data have 401 rows"), "{err}");
        let cut: String = text
            .lines()
            .take(text.lines().count() - 1)
            .map(|l| format!("{l}\n"))
            .collect();
        let err = read_crg(cut.as_bytes(), &ReadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("the last row stops after 8 of its 9 channels"), "{err}");
        let word = text.replacen(" 0.0000000", " zero     ", 1);
        let err = read_crg(word.as_bytes(), &ReadOptions::default())
            .unwrap_err()
            .to_string();
        assert!(err.contains("field 1: zero is not a number"), "{err}");
    }

    /// The egg box z = A sin(kx) sin(ky) of 8 long sections 10 mm apart
    /// behind a heading channel, as float32 or float64: the values the
    /// file holds, row by row (NaN at row 17 for v > 0).
    fn egg_box_values(nx: usize) -> Vec<Vec<f64>> {
        (0..nx)
            .map(|i| {
                let x = i as f64 * 0.0005;
                let mut row = vec![0.001 * i as f64];
                row.extend((0..8).map(|j| {
                    let y = -0.035 + 0.01 * j as f64;
                    if i == 17 && y > 0.0 {
                        f64::NAN
                    } else {
                        0.002 * (x * std::f64::consts::TAU / 0.02).sin() * (y * std::f64::consts::TAU / 0.08).sin()
                    }
                }));
                row
            })
            .collect()
    }

    /// A binary OpenCRG file of those values, as OpenCRG's writer lays it
    /// out (ipl_write.m): the header, the separator, the rows packed (K)
    /// or each rounded up to 80-byte records (L), NaN padding to a whole
    /// multiple of 80 bytes.
    fn binary_crg(format: &str, little_endian: bool, rows: &[Vec<f64>], end_u: bool) -> Vec<u8> {
        let mut head = String::from("$CT\ntexroll binary test surface\n$ROAD_CRG\nREFERENCE_LINE_START_U = 0.0\n");
        if end_u {
            head += &format!("REFERENCE_LINE_END_U = {}\n", 0.0005 * (rows.len() - 1) as f64);
        }
        head += "REFERENCE_LINE_INCREMENT = 0.0005\nREFERENCE_LINE_START_PHI = 0.25\n\
                 LONG_SECTION_V_RIGHT = -0.035\nLONG_SECTION_V_INCREMENT = 0.01\n$\n";
        head += &format!("$KD_DEFINITION\n#:{format}\nD:reference line phi,rad\n");
        for j in 1..=8 {
            head += &format!("D:long section {j},m\n");
        }
        head += "$\n$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$$\n";
        let double = format.as_bytes()[1] == b'D';
        let put = |out: &mut Vec<u8>, v: f64| match (double, little_endian) {
            (false, false) => out.extend((v as f32).to_be_bytes()),
            (false, true) => out.extend((v as f32).to_le_bytes()),
            (true, false) => out.extend(v.to_be_bytes()),
            (true, true) => out.extend(v.to_le_bytes()),
        };
        let mut data = Vec::new();
        for row in rows {
            for &v in row {
                put(&mut data, v);
            }
            if format.starts_with('L') {
                while data.len() % 80 != 0 {
                    put(&mut data, f64::NAN);
                }
            }
        }
        while data.len() % 80 != 0 {
            put(&mut data, f64::NAN);
        }
        let mut bytes = head.into_bytes();
        bytes.extend(data);
        bytes
    }

    fn read(bytes: &[u8]) -> Result<Surface, ReadError> {
        crate::profile::read_surface(bytes, &ReadOptions::default())
    }

    /// The heights a surface read from the egg box must hold, bit for bit:
    /// each long section's stored value, drop-outs aside.
    fn assert_holds_the_file(s: &Surface, values: &[Vec<f64>], as_f32: bool) {
        assert_eq!((s.nx, s.ny), (values.len(), 8));
        for (i, row) in values.iter().enumerate() {
            for j in 0..8 {
                let stored = if as_f32 { row[j + 1] as f32 as f64 } else { row[j + 1] };
                let got = s.heights_m[j * s.nx + i];
                if stored.is_nan() {
                    assert!(s.dropout[j * s.nx + i]);
                } else {
                    assert_eq!(got.to_bits(), stored.to_bits(), "row {i}, section {j}");
                }
            }
        }
    }

    #[test]
    fn a_binary_file_reads_back_to_the_bit() {
        let values = egg_box_values(401);
        let bytes = binary_crg("KRBI", false, &values, true);
        assert_eq!(crate::profile::shape_of(&bytes), crate::profile::Shape::Crg);
        let s = read(&bytes).unwrap();
        assert_holds_the_file(&s, &values, true);
        assert!((s.spacing_x_m - 0.0005).abs() < 1e-15 && (s.spacing_y_m - 0.01).abs() < 1e-12);
        assert!((s.y0_m + 0.035).abs() < 1e-12);
        assert_eq!(s.report.dropout_points, 4);
        assert_eq!(s.report.format, "OpenCRG KRBI");
        assert_eq!(s.report.delimiter, "binary, 4-byte IEEE 754");
        // The heading: row 0 from REFERENCE_LINE_START_PHI, then the
        // channel's 0.001 rad per row, to 0.4 rad at row 400.
        assert!(
            s.report.notes[0].contains("heading runs from 0.0010 to 0.4000 rad"),
            "{:?}",
            s.report.notes
        );
        // Doubles, and the L layout with each row on whole 80-byte records.
        for format in ["KDBI", "LDBI"] {
            let s = read(&binary_crg(format, false, &values, true)).unwrap();
            assert_holds_the_file(&s, &values, false);
        }
        let s = read(&binary_crg("LRBI", false, &values, true)).unwrap();
        assert_holds_the_file(&s, &values, true);
    }

    #[test]
    fn a_little_endian_file_is_read_and_said_to_be() {
        let values = egg_box_values(401);
        for format in ["KRBI", "KDBI"] {
            let s = read(&binary_crg(format, true, &values, true)).unwrap();
            assert_holds_the_file(&s, &values, format == "KRBI");
            assert!(
                s.report.notes.iter().any(|n| n.contains("little-endian")),
                "{:?}",
                s.report.notes
            );
        }
        let s = read(&binary_crg("KRBI", false, &values, true)).unwrap();
        assert!(!s.report.notes.iter().any(|n| n.contains("endian")));
    }

    #[test]
    fn without_an_end_the_rows_are_the_data_less_their_padding() {
        // 9 channels of 4 bytes: 401 rows are 14436 bytes, padded with NaN
        // to 14480; the padding's partial row is no row.
        let values = egg_box_values(401);
        let bytes = binary_crg("KRBI", false, &values, false);
        let s = read(&bytes).unwrap();
        assert_holds_the_file(&s, &values, true);
        // 400 rows are 14400 bytes, a whole number of records; 80 bytes of
        // NaN more are two whole rows of NaN, dropped as the writer's.
        let mut padded = binary_crg("KRBI", false, &values[..400], false);
        padded.extend(std::iter::repeat_n(f32::NAN.to_be_bytes(), 20).flatten());
        let s = read(&padded).unwrap();
        assert_eq!(s.nx, 400);
        assert!(
            s.report.notes.iter().any(|n| n.contains("2 trailing rows of NaN")),
            "{:?}",
            s.report.notes
        );
    }

    #[test]
    fn a_cut_binary_file_is_refused_at_its_byte() {
        let values = egg_box_values(401);
        let whole = binary_crg("KRBI", false, &values, true);
        let cut = &whole[..whole.len() - 200];
        let err = read(cut).unwrap_err().to_string();
        let at = format!(
            "the binary data stop at byte {} of the file, in row 397 of the 401 rows",
            cut.len()
        );
        assert!(err.contains(&at), "{err}");
        // With no u range, a cut of more than the padding is refused too.
        let open = binary_crg("KRBI", false, &values, false);
        let cut = &open[..open.len() - 100];
        let err = read(cut).unwrap_err().to_string();
        assert!(
            err.contains(&format!("the binary data stop at byte {} of the file", cut.len())),
            "{err}"
        );
    }

    #[test]
    fn profiles_and_other_binary_files_are_told_apart() {
        use crate::profile::{read_profile, shape_of, Shape};
        let values = egg_box_values(401);
        let err = read_profile(&binary_crg("KRBI", false, &values, true), &ReadOptions::default()).unwrap_err();
        assert!(err.to_string().contains("an OpenCRG road surface"), "{err}");
        // A text profile reads as it did.
        let text = b"x_mm,z_mm\n0,0.10\n0.5,0.25\n1.0,-0.05\n";
        assert_eq!(shape_of(text), Shape::Line);
        assert!(!is_crg_file(text));
        // A PNG is named as one.
        let png = b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10";
        let err = read_profile(png, &ReadOptions::default()).unwrap_err().to_string();
        assert!(err.starts_with("this is a PNG image"), "{err}");
    }
}
