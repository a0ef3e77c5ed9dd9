//! Reading a measured frequency response function of a road surface: a
//! delimited text table, one frequency per line, with magnitude and phase or
//! real and imaginary parts, of any of the four point FRFs a shaker test
//! gives. Everything is turned into the dynamic stiffness K = F/x that the
//! report fits (appendix C, section 4.1: "the transfer function from force
//! to position"), with the time dependence e^{iωt}.
//!
//! What each column is comes from the header where it says so (`freq`,
//! `mag [dB]`, `phase (deg)`, `re`, `im`, `impedance`, `F/v`…) and from
//! [`FrfReading`] where it does not; the report of the read says which.

use rustfft::num_complex::Complex64;
use serde::{Deserialize, Serialize};

use crate::error::Error;

/// Largest FRF file taken, bytes.
pub const MAX_FRF_BYTES: usize = 4 * 1024 * 1024;
/// Fewest frequencies a fit needs (twice the two-mass model's parameters).
pub const MIN_FRF_POINTS: usize = 8;

/// Which point FRF the file holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Quantity {
    /// F/x, N/m.
    Stiffness,
    /// F/v, N·s/m.
    Impedance,
    /// x/F, m/N.
    Receptance,
    /// v/F (admittance), m/(N·s).
    Mobility,
}

impl Quantity {
    pub fn parse(s: &str) -> Option<Quantity> {
        match s.trim().to_ascii_lowercase().as_str() {
            "stiffness" | "dynamic-stiffness" | "f/x" => Some(Quantity::Stiffness),
            "impedance" | "f/v" => Some(Quantity::Impedance),
            "receptance" | "compliance" | "x/f" => Some(Quantity::Receptance),
            "mobility" | "admittance" | "v/f" => Some(Quantity::Mobility),
            _ => None,
        }
    }

    /// The quantities a text names (column names, or a `quantity:` comment).
    fn named_in(text: &str) -> Vec<Quantity> {
        let t = text.to_ascii_lowercase();
        let has = |words: &[&str]| words.iter().any(|w| t.contains(w));
        let mut found = Vec::new();
        if has(&["receptance", "compliance", "x/f"]) {
            found.push(Quantity::Receptance);
        }
        if has(&["mobility", "admittance", "v/f"]) {
            found.push(Quantity::Mobility);
        }
        if has(&["impedance", "f/v"]) {
            found.push(Quantity::Impedance);
        }
        if has(&["stiffness", "f/x"]) {
            found.push(Quantity::Stiffness);
        }
        found
    }

    /// K = F/x from this quantity's value at ω.
    fn to_stiffness(self, h: Complex64, omega: f64) -> Complex64 {
        let i_omega = Complex64::new(0.0, omega);
        match self {
            Quantity::Stiffness => h,
            Quantity::Receptance => 1.0 / h,
            Quantity::Impedance => i_omega * h,
            Quantity::Mobility => i_omega / h,
        }
    }
}

/// How the magnitude column is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MagnitudeScale {
    Linear,
    /// 20 log10(|H| / 1 SI unit), e.g. dB re 1 N/m for a stiffness.
    Decibel,
}

/// The phase column's unit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PhaseUnit {
    Degrees,
    Radians,
}

/// Reading options; `None` means "from the header, else detected".
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(default)]
pub struct FrfReading {
    pub quantity: Option<Quantity>,
    pub magnitude: Option<MagnitudeScale>,
    pub phase: Option<PhaseUnit>,
    /// The file's phase follows e^{−iωt}: take the complex conjugate.
    pub conjugate: bool,
}

/// A measured FRF as dynamic stiffness, with how it was read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeasuredFrf {
    pub frequency_hz: Vec<f64>,
    /// K = F/x at each frequency, N/m (re, im).
    pub stiffness_re: Vec<f64>,
    pub stiffness_im: Vec<f64>,
    pub quantity: Quantity,
    /// What was read how, and from where (header, option, detected).
    pub notes: Vec<String>,
}

impl MeasuredFrf {
    pub fn stiffness(&self, i: usize) -> Complex64 {
        Complex64::new(self.stiffness_re[i], self.stiffness_im[i])
    }
    pub fn len(&self) -> usize {
        self.frequency_hz.len()
    }
    pub fn is_empty(&self) -> bool {
        self.frequency_hz.is_empty()
    }
    /// An FRF from stiffness values (synthetic data, tests).
    pub fn from_stiffness(frequency_hz: Vec<f64>, k: &[Complex64]) -> MeasuredFrf {
        MeasuredFrf {
            frequency_hz,
            stiffness_re: k.iter().map(|c| c.re).collect(),
            stiffness_im: k.iter().map(|c| c.im).collect(),
            quantity: Quantity::Stiffness,
            notes: Vec::new(),
        }
    }
}

/// The role of a column, from its header name.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Role {
    Frequency,
    Magnitude,
    Phase,
    Real,
    Imaginary,
}

fn role_of(name: &str) -> Option<Role> {
    let n = name.trim().to_ascii_lowercase();
    let word = n.split(|c: char| !c.is_alphanumeric()).next().unwrap_or("");
    if n.contains("freq") || word == "f" || word == "hz" {
        Some(Role::Frequency)
    } else if n.contains("phase") || n.contains("angle") || word == "phi" || word == "arg" {
        Some(Role::Phase)
    } else if n.contains("mag") || n.contains("amp") || n.contains("abs") || n.contains("level") || n.contains("db") {
        Some(Role::Magnitude)
    } else if n.contains("real") || word == "re" {
        Some(Role::Real)
    } else if n.contains("imag") || word == "im" {
        Some(Role::Imaginary)
    } else {
        None
    }
}

fn frf_error(message: impl Into<String>) -> Error {
    Error::Analysis(format!("FRF: {}", message.into()))
}

fn split_fields(line: &str) -> Vec<&str> {
    let sep: &[char] = if line.contains(';') {
        &[';']
    } else if line.contains(',') {
        &[',']
    } else if line.contains('\t') {
        &['\t']
    } else {
        &[' ']
    };
    line.split(sep).map(str::trim).filter(|s| !s.is_empty()).collect()
}

/// A number, with a decimal comma allowed when the fields are split by ';'
/// or tabs.
fn number(field: &str) -> Option<f64> {
    field
        .parse::<f64>()
        .ok()
        .or_else(|| field.replace(',', ".").parse::<f64>().ok())
}

/// The file's lines: an optional header, comment text, numeric rows.
struct Table {
    names: Vec<String>,
    has_header: bool,
    comments: String,
    /// (line number, values) of each numeric row.
    rows: Vec<(usize, Vec<f64>)>,
}

fn parse_table(bytes: &[u8]) -> Result<Table, Error> {
    if bytes.len() > MAX_FRF_BYTES {
        return Err(frf_error(format!(
            "the file is {} bytes; the limit is {MAX_FRF_BYTES} bytes (4 MiB)",
            bytes.len()
        )));
    }
    let text = std::str::from_utf8(bytes).map_err(|e| {
        frf_error(format!(
            "not UTF-8 text (byte {}); an FRF is a delimited text table",
            e.valid_up_to()
        ))
    })?;
    let mut table = Table {
        names: Vec::new(),
        has_header: false,
        comments: String::new(),
        rows: Vec::new(),
    };
    for (n, raw) in text.lines().enumerate() {
        let line = raw.trim().trim_start_matches('\u{feff}');
        if line.is_empty() {
            continue;
        }
        if line.starts_with('#') || line.starts_with('%') || line.starts_with("//") {
            table.comments.push_str(line);
            table.comments.push('\n');
            continue;
        }
        let fields = split_fields(line);
        match fields.iter().map(|f| number(f)).collect::<Option<Vec<f64>>>() {
            Some(v) => table.rows.push((n + 1, v)),
            None if table.rows.is_empty() && !table.has_header => {
                table.names = fields.iter().map(|s| s.to_string()).collect();
                table.has_header = true;
            }
            None => {
                let bad = fields.iter().find(|f| number(f).is_none()).copied().unwrap_or("");
                return Err(frf_error(format!("line {}: `{bad}` is not a number", n + 1)));
            }
        }
    }
    if table.rows.is_empty() {
        return Err(frf_error(
            "no numeric rows: expected frequency and two columns (magnitude and phase, or real and imaginary parts)",
        ));
    }
    let width = table.rows[0].1.len();
    if let Some((line, v)) = table.rows.iter().find(|(_, v)| v.len() != width) {
        return Err(frf_error(format!(
            "line {line}: {} fields where the first row has {width}",
            v.len()
        )));
    }
    if let Some((line, _)) = table.rows.iter().find(|(_, v)| v.iter().any(|x| !x.is_finite())) {
        return Err(frf_error(format!("line {line}: a value is not finite")));
    }
    Ok(table)
}

/// Which columns hold what: frequency, and (magnitude, phase) or (re, im).
struct Columns {
    frequency: usize,
    a: usize,
    b: usize,
    polar: bool,
}

fn columns_of(table: &Table, notes: &mut Vec<String>) -> Result<Columns, Error> {
    let width = table.rows[0].1.len();
    let roles: Vec<Option<Role>> = table.names.iter().map(|n| role_of(n)).collect();
    let find = |r: Role| roles.iter().position(|x| *x == Some(r));
    let frequency = find(Role::Frequency).unwrap_or(0);
    let columns = match (find(Role::Real), find(Role::Imaginary), find(Role::Magnitude), find(Role::Phase)) {
        (Some(a), Some(b), _, _) => Columns { frequency, a, b, polar: false },
        (_, _, Some(a), Some(b)) => Columns { frequency, a, b, polar: true },
        _ if width == 3 => {
            notes.push(if table.has_header {
                "columns not named as frequency, magnitude/phase or re/im: taken as frequency, magnitude, phase".into()
            } else {
                "no header: columns taken as frequency, magnitude, phase".into()
            });
            Columns { frequency: 0, a: 1, b: 2, polar: true }
        }
        _ => {
            return Err(frf_error(format!(
                "{width} columns and no header naming them: give a header with frequency, magnitude and phase (or re and im) columns"
            )))
        }
    };
    if [columns.frequency, columns.a, columns.b].iter().any(|&c| c >= width) {
        return Err(frf_error(format!(
            "the header names more columns than the {width} each row has"
        )));
    }
    Ok(columns)
}

fn quantity_of(reading: &FrfReading, table: &Table, notes: &mut Vec<String>) -> Result<Quantity, Error> {
    if let Some(q) = reading.quantity {
        notes.push(format!("quantity {q:?} (option)"));
        return Ok(q);
    }
    // The column names and the comments say what the file holds. An
    // "impedance head" is the instrument (a force gauge and an
    // accelerometer in one, Ewins 2000 §3.5), which measures any of the
    // four FRFs: its name is no quantity.
    let comments = table
        .comments
        .to_ascii_lowercase()
        .replace("impedance head", "instrument");
    let text = format!("{comments}\n{}", table.names.join(" "));
    match Quantity::named_in(&text).as_slice() {
        [q] => {
            notes.push(format!("quantity {q:?} (named in the header)"));
            Ok(*q)
        }
        [] => Err(frf_error(
            "the header does not say which FRF this is: name it in a column or a comment (`# quantity: mobility`), or give it (CLI: --quantity stiffness|impedance|receptance|mobility)",
        )),
        several => Err(frf_error(format!(
            "the header names several quantities ({several:?}): give the one the file holds (CLI: --quantity)"
        ))),
    }
}

/// The frequency column: positive, finite and increasing.
fn frequencies(table: &Table, column: usize) -> Result<Vec<f64>, Error> {
    let f: Vec<f64> = table.rows.iter().map(|(_, v)| v[column]).collect();
    if let Some((line, v)) = table.rows.iter().find(|(_, v)| v[column] <= 0.0) {
        return Err(frf_error(format!(
            "line {line}: frequency {} Hz must be positive",
            v[column]
        )));
    }
    for (w, (line, _)) in f.windows(2).zip(table.rows.iter().skip(1)) {
        if w[1] <= w[0] {
            return Err(frf_error(format!(
                "line {line}: frequencies must increase ({} after {})",
                w[1], w[0]
            )));
        }
    }
    if f.len() < MIN_FRF_POINTS {
        return Err(frf_error(format!(
            "{} frequencies; a fit needs at least {MIN_FRF_POINTS}",
            f.len()
        )));
    }
    Ok(f)
}

fn magnitude_scale(reading: &FrfReading, name: &str, notes: &mut Vec<String>) -> MagnitudeScale {
    match reading.magnitude {
        Some(s) => {
            notes.push(format!("magnitude {s:?} (option)"));
            s
        }
        None if name.to_ascii_lowercase().contains("db") => {
            notes.push("magnitude in dB re 1 SI unit (named in the header)".into());
            MagnitudeScale::Decibel
        }
        None => {
            notes.push("magnitude linear (the header does not say dB)".into());
            MagnitudeScale::Linear
        }
    }
}

fn phase_unit(reading: &FrfReading, name: &str, phases: &[f64], notes: &mut Vec<String>) -> PhaseUnit {
    let lower = name.to_ascii_lowercase();
    if let Some(u) = reading.phase {
        notes.push(format!("phase in {u:?} (option)"));
        return u;
    }
    if lower.contains("rad") {
        notes.push("phase in radians (named in the header)".into());
        return PhaseUnit::Radians;
    }
    if lower.contains("deg") || lower.contains('°') {
        notes.push("phase in degrees (named in the header)".into());
        return PhaseUnit::Degrees;
    }
    let big = phases.iter().any(|p| p.abs() > std::f64::consts::PI + 1e-6);
    let u = if big { PhaseUnit::Degrees } else { PhaseUnit::Radians };
    notes.push(format!(
        "phase in {u:?} (detected: |phase| {} π somewhere; say --phase-units to be sure)",
        if big { "exceeds" } else { "stays within" }
    ));
    u
}

/// The complex values of the file's quantity, row by row.
fn values_of(
    table: &Table,
    c: &Columns,
    reading: &FrfReading,
    notes: &mut Vec<String>,
) -> Result<Vec<Complex64>, Error> {
    let name = |i: usize| table.names.get(i).map(String::as_str).unwrap_or("");
    let values: Vec<Complex64> = if c.polar {
        let scale = magnitude_scale(reading, name(c.a), notes);
        let phases: Vec<f64> = table.rows.iter().map(|(_, v)| v[c.b]).collect();
        let unit = phase_unit(reading, name(c.b), &phases, notes);
        if let Some((line, _)) = table
            .rows
            .iter()
            .find(|(_, v)| scale == MagnitudeScale::Linear && v[c.a] <= 0.0)
        {
            return Err(frf_error(format!("line {line}: a linear magnitude must be positive")));
        }
        table
            .rows
            .iter()
            .map(|(_, v)| {
                let mag = match scale {
                    MagnitudeScale::Linear => v[c.a],
                    MagnitudeScale::Decibel => 10f64.powf(v[c.a] / 20.0),
                };
                let phase = match unit {
                    PhaseUnit::Degrees => v[c.b].to_radians(),
                    PhaseUnit::Radians => v[c.b],
                };
                Complex64::from_polar(mag, phase)
            })
            .collect()
    } else {
        notes.push("real and imaginary parts (named in the header)".into());
        table.rows.iter().map(|(_, v)| Complex64::new(v[c.a], v[c.b])).collect()
    };
    if let Some(((line, _), _)) = table.rows.iter().zip(&values).find(|(_, h)| h.norm() == 0.0) {
        return Err(frf_error(format!("line {line}: a zero value has no inverse")));
    }
    Ok(values)
}

/// Reads an FRF table (module docs).
pub fn read_frf(bytes: &[u8], reading: &FrfReading) -> Result<MeasuredFrf, Error> {
    let table = parse_table(bytes)?;
    let mut notes = Vec::new();
    let columns = columns_of(&table, &mut notes)?;
    let quantity = quantity_of(reading, &table, &mut notes)?;
    let frequency_hz = frequencies(&table, columns.frequency)?;
    let values = values_of(&table, &columns, reading, &mut notes)?;
    let mut k: Vec<Complex64> = values
        .iter()
        .zip(&frequency_hz)
        .map(|(h, f)| quantity.to_stiffness(*h, 2.0 * std::f64::consts::PI * f))
        .collect();
    if let Some(((line, _), _)) = table
        .rows
        .iter()
        .zip(&k)
        .find(|(_, c)| !(c.re.is_finite() && c.im.is_finite()))
    {
        return Err(frf_error(format!(
            "line {line}: the value gives no finite dynamic stiffness (too large or too small for its unit)"
        )));
    }
    if reading.conjugate {
        k.iter_mut().for_each(|c| *c = c.conj());
        notes.push("conjugated (the file's phase follows e^{−iωt})".into());
    }
    let negative = k.iter().filter(|c| c.im < 0.0).count();
    if negative * 2 > k.len() {
        notes.push(format!(
            "Im K < 0 at {negative} of {} frequencies: a passive surface has Im K ≥ 0 with e^{{iωt}}; the file may use e^{{−iωt}} (CLI: --conjugate)",
            k.len()
        ));
    }
    let mut frf = MeasuredFrf::from_stiffness(frequency_hz, &k);
    frf.quantity = quantity;
    frf.notes = notes;
    Ok(frf)
}

/// Writes K as a table this reader takes back (the bundled example).
pub fn write_stiffness_table(frf: &MeasuredFrf, header: &str) -> String {
    let mut out = String::from(header);
    out.push_str("frequency_hz,magnitude_db_re_1N_per_m,phase_deg\n");
    for i in 0..frf.len() {
        let k = frf.stiffness(i);
        out.push_str(&format!(
            "{:.3},{:.4},{:.3}\n",
            frf.frequency_hz[i],
            20.0 * k.norm().log10(),
            k.arg().to_degrees()
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn k_at(frf: &MeasuredFrf, i: usize) -> Complex64 {
        frf.stiffness(i)
    }

    #[test]
    fn the_four_quantities_give_one_stiffness() {
        let k = Complex64::new(2e5, 3e3);
        let f = [100.0, 200.0, 300.0, 400.0, 500.0, 600.0, 700.0, 800.0];
        let table = |name: &str, h: &dyn Fn(f64) -> Complex64| {
            let mut s = format!("frequency [Hz], re {name}, im {name}\n");
            for &fi in &f {
                let v = h(2.0 * PI * fi);
                s.push_str(&format!("{fi}, {:e}, {:e}\n", v.re, v.im));
            }
            s
        };
        let i = Complex64::i();
        type Frf = Box<dyn Fn(f64) -> Complex64>;
        let cases: [(&str, Frf); 4] = [
            ("stiffness", Box::new(move |_| k)),
            ("receptance", Box::new(move |_| 1.0 / k)),
            ("impedance", Box::new(move |w| k / (i * w))),
            ("mobility", Box::new(move |w| i * w / k)),
        ];
        for (name, h) in cases {
            let frf = read_frf(table(name, &*h).as_bytes(), &FrfReading::default()).unwrap();
            for j in 0..frf.len() {
                assert!((k_at(&frf, j) - k).norm() < 1e-9 * k.norm(), "{name}");
            }
        }
    }

    #[test]
    fn decibels_and_degrees_from_the_header_or_detected() {
        let mut s = String::from("# quantity: dynamic stiffness\nfreq_hz;mag_db;phase_deg\n");
        for j in 0..8 {
            s.push_str(&format!("{};106,0206;45\n", 100 + j * 10));
        }
        let frf = read_frf(s.as_bytes(), &FrfReading::default()).unwrap();
        let k = k_at(&frf, 0);
        assert!((k.norm() - 2e5).abs() < 1.0, "{}", k.norm());
        assert!((k.arg() - PI / 4.0).abs() < 1e-9);
        // Without units in the header: degrees detected from the range.
        let bare: String = (0..8).map(|j| format!("{} 2e5 45\n", 100 + j)).collect();
        let q = FrfReading {
            quantity: Some(Quantity::Stiffness),
            ..Default::default()
        };
        let frf = read_frf(bare.as_bytes(), &q).unwrap();
        assert!((k_at(&frf, 3).arg() - PI / 4.0).abs() < 1e-12);
        assert!(frf.notes.iter().any(|n| n.contains("detected")));
    }

    #[test]
    fn radians_linear_magnitudes_and_the_other_time_convention() {
        // A receptance 1/K with K = 2e5 e^{i 30°}, linear magnitude, radians,
        // written with e^{−iωt} (phase negated): --conjugate reads it back.
        let k = Complex64::from_polar(2e5, 30f64.to_radians());
        let h = (1.0 / k).conj();
        let rows: String = (0..8)
            .map(|j| format!("{},{:e},{}\n", 100 + 10 * j, h.norm(), h.arg()))
            .collect();
        let text = format!("freq [Hz],magnitude,phase [rad]\n{rows}");
        let reading = FrfReading {
            quantity: Some(Quantity::Receptance),
            conjugate: true,
            ..Default::default()
        };
        let frf = read_frf(text.as_bytes(), &reading).unwrap();
        assert!((frf.stiffness(0) - k).norm() < 1e-9 * k.norm());
        // Unconjugated, Im K < 0: noted as the likely cause.
        let plain = FrfReading {
            conjugate: false,
            ..reading
        };
        let frf = read_frf(text.as_bytes(), &plain).unwrap();
        assert!(frf.notes.iter().any(|n| n.contains("--conjugate")));
        // A comment naming only the instrument names no quantity; a
        // `quantity:` line or a comment naming one does, and two named
        // quantities are refused.
        let body: String = (0..8).map(|j| format!("{},100,10\n", 100 + j)).collect();
        let with = |head: &str| {
            read_frf(
                format!("{head}freq,mag [dB],phase [deg]\n{body}").as_bytes(),
                &FrfReading::default(),
            )
        };
        assert!(with("# measured with an impedance head\n").is_err());
        // A comment that names the quantity is read as a header cell is.
        assert_eq!(
            with("# mobility v/F measured with an impedance head\n")
                .unwrap()
                .quantity,
            Quantity::Mobility
        );
        assert_eq!(with("% receptance x/F\n").unwrap().quantity, Quantity::Receptance);
        assert_eq!(
            with("# quantity: dynamic stiffness\n").unwrap().quantity,
            Quantity::Stiffness
        );
        assert!(with("# quantity: stiffness and mobility\n")
            .unwrap_err()
            .to_string()
            .contains("several"));
        // A magnitude beyond f64 is refused by line, not passed on as inf.
        let huge = format!(
            "# quantity: stiffness\nf,mag [dB],phase [deg]\n{}",
            (0..8)
                .map(|j| format!("{},{},0\n", 100 + j, if j == 3 { 7000 } else { 100 }))
                .collect::<String>()
        );
        assert!(read_frf(huge.as_bytes(), &FrfReading::default())
            .unwrap_err()
            .to_string()
            .contains("line 6"));
    }

    #[test]
    fn bad_files_are_named_by_line() {
        let q = FrfReading {
            quantity: Some(Quantity::Stiffness),
            ..Default::default()
        };
        let msg = |s: &str, r: &FrfReading| read_frf(s.as_bytes(), r).unwrap_err().to_string();
        assert!(msg("f,mag,phase\n1,2,3\n2,x,4\n", &q).contains("line 3"));
        let rows: String = (0..9).map(|j| format!("{},1,0\n", 10 - j)).collect();
        assert!(msg(&rows, &q).contains("must increase"));
        let rows: String = (1..10).map(|j| format!("{j},1,0\n")).collect();
        assert!(msg(&rows, &FrfReading::default()).contains("--quantity"));
        assert!(msg("1,2,3\n2,3,4\n", &q).contains("at least 8"));
        assert!(msg("", &q).contains("no numeric rows"));
    }
}
