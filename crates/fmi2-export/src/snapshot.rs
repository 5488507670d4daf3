//! FMU state snapshots (`fmi2GetFMUstate`) and their byte serialization.
//!
//! Layout (little-endian): the magic `FMI2SNAP`, the format version (u16),
//! the model identifier and the GUID (each a u64 length and UTF-8 bytes), the
//! instance state (u8), the time, the Real, Integer and Boolean values (each
//! a u64 count and f64 bit patterns), the model's own state (a u64 length
//! and its bytes, [`crate::saved`]), the String values, and last the CRC-32
//! (IEEE) of every byte before it. A state whose checksum, magic,
//! version, lengths or trailing bytes do not check out is refused whole.

use crate::state::State;
use crate::values::Values;

const MAGIC: &[u8; 8] = b"FMI2SNAP";
/// Bumped whenever the layout changes; older states are refused by name.
pub const FORMAT_VERSION: u16 = 6;

#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub model_identifier: String,
    pub guid: String,
    pub state: State,
    pub time: f64,
    pub values: Values,
    pub model: Vec<u8>,
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len());
        let end = end.ok_or("serialized FMU state is truncated")?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn len(&mut self) -> Result<usize, String> {
        let n = self.u64()? as usize;
        if n > self.bytes.len() {
            return Err("serialized FMU state has an impossible length".into());
        }
        Ok(n)
    }
    fn string(&mut self, what: &str) -> Result<String, String> {
        let n = self.len()?;
        String::from_utf8(self.take(n)?.to_vec())
            .map_err(|_| format!("serialized {what} is not UTF-8"))
    }
    fn bytes(&mut self) -> Result<Vec<u8>, String> {
        let n = self.len()?;
        Ok(self.take(n)?.to_vec())
    }
    fn f64s(&mut self) -> Result<Vec<f64>, String> {
        let n = self.len()?;
        (0..n).map(|_| Ok(f64::from_bits(self.u64()?))).collect()
    }
}

fn put_f64s(out: &mut Vec<u8>, xs: impl ExactSizeIterator<Item = f64>) {
    out.extend_from_slice(&(xs.len() as u64).to_le_bytes());
    for x in xs {
        out.extend_from_slice(&x.to_bits().to_le_bytes());
    }
}

fn put_text(out: &mut Vec<u8>, text: &str) {
    out.extend_from_slice(&(text.len() as u64).to_le_bytes());
    out.extend_from_slice(text.as_bytes());
}

impl Snapshot {
    /// Little-endian, bit-exact encoding with a trailing CRC-32.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        for text in [&self.model_identifier, &self.guid] {
            put_text(&mut out, text);
        }
        out.push(self.state as u8);
        out.extend_from_slice(&self.time.to_bits().to_le_bytes());
        put_f64s(&mut out, self.values.real.iter().copied());
        put_f64s(&mut out, self.values.integer.iter().map(|i| *i as f64));
        put_f64s(
            &mut out,
            self.values.boolean.iter().map(|b| *b as u8 as f64),
        );
        out.extend_from_slice(&(self.model.len() as u64).to_le_bytes());
        out.extend_from_slice(&self.model);
        out.extend_from_slice(&(self.values.text.len() as u64).to_le_bytes());
        for text in &self.values.text {
            put_text(&mut out, text);
        }
        let crc = crc32fast::hash(&out);
        out.extend_from_slice(&crc.to_le_bytes());
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        if bytes.len() < MAGIC.len() + 2 + 4 || &bytes[..MAGIC.len()] != MAGIC {
            return Err("not a serialized FMU state of this library (bad magic)".into());
        }
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes(tail.try_into().expect("4 bytes"));
        let actual = crc32fast::hash(body);
        if stored != actual {
            return Err(format!(
                "serialized FMU state is corrupt: CRC-32 {actual:08x} of its {} bytes does not match the stored {stored:08x}",
                body.len()
            ));
        }
        let mut r = Reader {
            bytes: body,
            at: MAGIC.len(),
        };
        let version = u16::from_le_bytes(r.take(2)?.try_into().expect("2 bytes"));
        if version != FORMAT_VERSION {
            return Err(format!(
                "serialized FMU state has format version {version}; this library reads version {FORMAT_VERSION}"
            ));
        }
        let model_identifier = r.string("model identifier")?;
        let guid = r.string("GUID")?;
        let state = State::from_code(r.take(1)?[0])
            .ok_or("serialized FMU state has an unknown instance state")?;
        let time = f64::from_bits(r.u64()?);
        let real = r.f64s()?;
        let integer = r.f64s()?.into_iter().map(|x| x as i32).collect();
        let boolean = r.f64s()?.into_iter().map(|x| x != 0.0).collect();
        let model = r.bytes()?;
        let n_text = r.len()?;
        let text = (0..n_text)
            .map(|_| r.string("String value"))
            .collect::<Result<_, _>>()?;
        if r.at != body.len() {
            return Err("serialized FMU state has trailing bytes".into());
        }
        Ok(Self {
            model_identifier,
            guid,
            state,
            time,
            values: Values {
                real,
                integer,
                boolean,
                text,
            },
            model,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            model_identifier: "Model".into(),
            guid: "{abc}".into(),
            state: State::StepComplete,
            time: 0.1 + 0.2,
            values: Values {
                real: vec![1.0 / 3.0, -0.0, f64::MIN_POSITIVE],
                integer: vec![-7, 2],
                boolean: vec![true, false],
                text: vec!["data/rao.csv".into(), String::new()],
            },
            model: crate::saved::to_bytes(&[std::f64::consts::PI; 19]),
        }
    }

    #[test]
    fn bytes_round_trip_exactly() {
        let s = sample();
        let b = s.to_bytes();
        assert_eq!(Snapshot::from_bytes(&b).unwrap(), s);
        assert!(Snapshot::from_bytes(&b[..b.len() - 1]).is_err());
        let mut bad = b.clone();
        bad[0] = b'X';
        assert!(Snapshot::from_bytes(&bad).is_err());
    }

    /// Every single-bit flip anywhere, checksum included, is refused.
    #[test]
    fn every_flipped_bit_is_refused() {
        let b = sample().to_bytes();
        for i in 0..b.len() {
            for bit in 0..8 {
                let mut bad = b.clone();
                bad[i] ^= 1 << bit;
                assert!(Snapshot::from_bytes(&bad).is_err(), "byte {i} bit {bit}");
            }
        }
    }

    #[test]
    fn a_state_of_another_format_version_is_refused_by_name() {
        let mut b = sample().to_bytes();
        b[8] = 1;
        b[9] = 0;
        let n = b.len() - 4;
        let crc = crc32fast::hash(&b[..n]);
        b[n..].copy_from_slice(&crc.to_le_bytes());
        let e = Snapshot::from_bytes(&b).unwrap_err();
        assert!(e.contains("format version 1"), "{e}");
    }
}
