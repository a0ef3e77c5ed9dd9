//! Binary files that are no profile, told by their first bytes, so that a
//! refusal names what the file is. Signatures from each format's own
//! specification (PNG: ISO/IEC 15948 §5.2; PDF: ISO 32000-1 §7.5.2; ZIP:
//! PKWARE APPNOTE 4.3.7; gzip: RFC 1952 §2.3.1; the rest from their
//! publishers' format documents), plus text in UTF-16, which Windows
//! programs write and a byte-oriented reader sees as binary.

/// What a binary file is, with advice where the fix is known.
pub(super) fn binary_format(bytes: &[u8]) -> Option<&'static str> {
    const SIGNATURES: &[(&[u8], &str)] = &[
        (b"\x89PNG\r\n\x1a\n", "a PNG image"),
        (b"\xff\xd8\xff", "a JPEG image"),
        (b"GIF8", "a GIF image"),
        (b"II*\0", "a TIFF image"),
        (b"MM\0*", "a TIFF image"),
        (b"%PDF-", "a PDF document"),
        (
            b"PK\x03\x04",
            "a ZIP archive (an .xlsx workbook is one): unzip it, or save the sheet as CSV",
        ),
        (b"\x1f\x8b", "a gzip-compressed file: gunzip it first"),
        (b"BZh", "a bzip2-compressed file: bunzip2 it first"),
        (b"\xfd7zXZ\0", "an xz-compressed file: unxz it first"),
        (b"7z\xbc\xaf\x27\x1c", "a 7-Zip archive: unpack it first"),
        (
            b"\xd0\xcf\x11\xe0\xa1\xb1\x1a\xe1",
            "an old Office file (.xls, .doc): save the sheet as CSV",
        ),
        (b"\x89HDF\r\n\x1a\n", "an HDF5 file (MATLAB -v7.3, many instruments)"),
        (
            b"MATLAB 5.0 MAT-file",
            "a MATLAB MAT-file: save the heights with writematrix as text",
        ),
        (b"CDF\x01", "a NetCDF file"),
        (b"CDF\x02", "a NetCDF file"),
        (b"SQLite format 3\0", "an SQLite database"),
        (b"\xff\xfe", "text in UTF-16 (little-endian): save it as UTF-8"),
        (b"\xfe\xff", "text in UTF-16 (big-endian): save it as UTF-8"),
    ];
    SIGNATURES
        .iter()
        .find(|(magic, _)| bytes.starts_with(magic))
        .map(|&(_, name)| name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_signatures_are_named() {
        assert_eq!(binary_format(b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR"), Some("a PNG image"));
        assert!(binary_format(b"PK\x03\x04\x14\0").unwrap().contains("xlsx"));
        assert!(binary_format(b"\xff\xfex\0,\0z\0").unwrap().contains("UTF-16"));
        assert_eq!(binary_format(b"0.0 1.5\n"), None);
        assert_eq!(binary_format(b""), None);
    }
}
