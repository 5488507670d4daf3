//! A model's own state as the bytes an FMU state carries
//! ([`crate::Model::save_state`]): a struct of named fields, serialized
//! with every number to the bit (JSON, each float written as the shortest
//! text that reads back as the same bits). A state that does not read back
//! as the struct is refused with what did not fit.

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
}
