//! Minimal writer of NumPy `.npy` files (format version 1.0, little-endian float64, C order),
//! readable with `numpy.load`.
//!
//! Layout: the magic `\x93NUMPY`, version bytes `1 0`, a little-endian `u16` header length, an
//! ASCII header `{'descr': '<f8', 'fortran_order': False, 'shape': (..), }` padded with spaces
//! and ended by `\n` so that the data starts at a multiple of 64 bytes, then the values.

use std::io::Write;
use std::path::Path;

use crate::SimError;

/// Alignment of the data offset: NumPy's format description asks for a multiple of 64 bytes
/// (older NumPy wrote 16, which 64 also satisfies).
const ALIGN: usize = 64;

/// Header bytes of a `.npy` file of float64 with `shape` (C order).
pub fn header(shape: &[usize]) -> Vec<u8> {
    let dims = match shape {
        [n] => format!("({n},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(usize::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut dict = format!("{{'descr': '<f8', 'fortran_order': False, 'shape': {dims}, }}");
    let preamble = 6 + 2 + 2;
    let total = (preamble + dict.len() + 1).div_ceil(ALIGN) * ALIGN;
    while preamble + dict.len() + 1 < total {
        dict.push(' ');
    }
    dict.push('\n');
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"\x93NUMPY\x01\x00");
    // The dict is a few dozen bytes, far below u16::MAX.
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

/// Writes `data` (row-major, `shape.iter().product()` values) as a float64 `.npy` file.
pub fn write(path: &Path, shape: &[usize], data: &[f64]) -> Result<(), SimError> {
    let err = |e: std::io::Error| SimError::output(path.display(), e);
    let expected: usize = shape.iter().product();
    if expected != data.len() {
        return Err(SimError::output(
            path.display(),
            format!(
                "shape {shape:?} needs {expected} values, got {}",
                data.len()
            ),
        ));
    }
    let file = std::fs::File::create(path).map_err(err)?;
    let mut w = std::io::BufWriter::new(file);
    w.write_all(&header(shape)).map_err(err)?;
    for v in data {
        w.write_all(&v.to_le_bytes()).map_err(err)?;
    }
    w.flush().map_err(err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_is_aligned_and_describes_the_shape() {
        for shape in [&[3usize][..], &[200, 17], &[123_456_789, 42]] {
            let h = header(shape);
            assert_eq!(h.len() % ALIGN, 0);
            assert_eq!(&h[..8], b"\x93NUMPY\x01\x00");
            let len = u16::from_le_bytes([h[8], h[9]]) as usize;
            assert_eq!(len + 10, h.len());
            let text = std::str::from_utf8(&h[10..]).unwrap();
            assert!(text.ends_with('\n'));
            assert!(text.contains("'descr': '<f8'"));
            assert!(text.contains("'fortran_order': False"));
        }
        let h = header(&[3]);
        assert!(
            std::str::from_utf8(&h[10..])
                .unwrap()
                .contains("'shape': (3,)")
        );
        let h = header(&[200, 17]);
        assert!(
            std::str::from_utf8(&h[10..])
                .unwrap()
                .contains("'shape': (200, 17)")
        );
    }
}
