//! A model's own state as the bytes an FMU state carries
//! ([`crate::Model::save_state`]): a struct of named fields, serialized
//! with every number to the bit (JSON, each float written as the shortest
//! text that reads back as the same bits), or for a model whose state is a
//! plain list of numbers, their bit patterns. A state that does not read
//! back as the struct is refused with what did not fit.

use serde::de::DeserializeOwned;
use serde::Serialize;

/// `state` as bytes that [`from_bytes`] reads back exactly.
pub fn to_bytes<T: Serialize>(state: &T) -> Vec<u8> {
    serde_json::to_vec(state).expect("a model state of numbers always serializes")
}

/// The `what` of `bytes` (as [`to_bytes`] wrote it), or why it is not one:
/// a missing or unknown field, a number out of its type, a non-finite
/// number (JSON has none), a truncated text.
pub fn from_bytes<T: DeserializeOwned>(bytes: &[u8], what: &str) -> Result<T, String> {
    serde_json::from_slice(bytes).map_err(|e| format!("{what} does not read back: {e}"))
}

/// Numbers as their little-endian bit patterns.
pub fn numbers_to_bytes(numbers: &[f64]) -> Vec<u8> {
    numbers
        .iter()
        .flat_map(|x| x.to_bits().to_le_bytes())
        .collect()
}

/// The numbers of [`numbers_to_bytes`]; refused when the bytes are not a
/// whole number of them.
pub fn numbers_from_bytes(bytes: &[u8]) -> Result<Vec<f64>, String> {
    if !bytes.len().is_multiple_of(8) {
        return Err(format!(
            "the model state has {} bytes, not a whole number of 8-byte numbers",
            bytes.len()
        ));
    }
    Ok(bytes
        .chunks_exact(8)
        .map(|c| f64::from_bits(u64::from_le_bytes(c.try_into().expect("8 bytes"))))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    struct Sample {
        x: Vec<f64>,
        seed: u64,
        share: f64,
    }

    fn awkward() -> Vec<f64> {
        vec![
            0.1 + 0.2,
            -0.0,
            f64::MIN_POSITIVE,
            f64::MIN_POSITIVE / 3.0,
            f64::MAX,
            1.0 / 3.0,
            -2.5e-300,
            std::f64::consts::PI,
        ]
    }

    #[test]
    fn a_state_struct_reads_back_to_the_bit() {
        let s = Sample {
            x: awkward(),
            seed: u64::MAX - 3,
            share: 0.75,
        };
        let back: Sample = from_bytes(&to_bytes(&s), "sample").unwrap();
        for (a, b) in s.x.iter().zip(&back.x) {
            assert_eq!(a.to_bits(), b.to_bits(), "{a:e}");
        }
        assert_eq!(back, s);
    }

    #[test]
    fn a_state_that_does_not_fit_is_refused_with_what_is_wrong() {
        let bytes = to_bytes(&Sample {
            x: vec![1.0],
            seed: 1,
            share: 0.5,
        });
        let text = String::from_utf8(bytes.clone()).unwrap();
        let missing = text.replace(",\"share\":0.5", "");
        let e = from_bytes::<Sample>(missing.as_bytes(), "sample").unwrap_err();
        assert!(e.contains("sample") && e.contains("share"), "{e}");
        let e = from_bytes::<Sample>(&bytes[..bytes.len() - 2], "sample").unwrap_err();
        assert!(e.contains("does not read back"), "{e}");
        let negative = text.replace("\"seed\":1", "\"seed\":-1");
        assert!(from_bytes::<Sample>(negative.as_bytes(), "sample").is_err());
    }

    #[test]
    fn numbers_read_back_to_the_bit_and_a_torn_list_is_refused() {
        let x = awkward();
        let back = numbers_from_bytes(&numbers_to_bytes(&x)).unwrap();
        assert!(x.iter().zip(&back).all(|(a, b)| a.to_bits() == b.to_bits()));
        let e = numbers_from_bytes(&numbers_to_bytes(&x)[..13]).unwrap_err();
        assert!(e.contains("13 bytes"), "{e}");
    }
}
