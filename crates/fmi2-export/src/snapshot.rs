//! FMU state snapshots (`fmi2GetFMUstate`) and their byte serialization.

use crate::state::State;
use crate::values::Values;

const MAGIC: &[u8; 8] = b"STWFMU01";

#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub guid: String,
    pub state: State,
    pub time: f64,
    pub values: Values,
    pub model: Vec<f64>,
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

impl Snapshot {
    /// Little-endian, bit-exact encoding.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = MAGIC.to_vec();
        out.extend_from_slice(&(self.guid.len() as u64).to_le_bytes());
        out.extend_from_slice(self.guid.as_bytes());
        out.push(self.state as u8);
        out.extend_from_slice(&self.time.to_bits().to_le_bytes());
        put_f64s(&mut out, self.values.real.iter().copied());
        put_f64s(&mut out, self.values.integer.iter().map(|i| *i as f64));
        put_f64s(
            &mut out,
            self.values.boolean.iter().map(|b| *b as u8 as f64),
        );
        put_f64s(&mut out, self.model.iter().copied());
        out
    }

    pub fn from_bytes(bytes: &[u8]) -> Result<Self, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(8)? != MAGIC {
            return Err("not a serialized FMU state of this library (bad magic)".into());
        }
        let n = r.len()?;
        let guid =
            String::from_utf8(r.take(n)?.to_vec()).map_err(|_| "serialized GUID is not UTF-8")?;
        let state = State::from_code(r.take(1)?[0])
            .ok_or("serialized FMU state has an unknown instance state")?;
        let time = f64::from_bits(r.u64()?);
        let real = r.f64s()?;
        let integer = r.f64s()?.into_iter().map(|x| x as i32).collect();
        let boolean = r.f64s()?.into_iter().map(|x| x != 0.0).collect();
        let model = r.f64s()?;
        if r.at != bytes.len() {
            return Err("serialized FMU state has trailing bytes".into());
        }
        Ok(Self {
            guid,
            state,
            time,
            values: Values {
                real,
                integer,
                boolean,
            },
            model,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bytes_round_trip_exactly() {
        let s = Snapshot {
            guid: "{abc}".into(),
            state: State::StepComplete,
            time: 0.1 + 0.2,
            values: Values {
                real: vec![1.0 / 3.0, -0.0, f64::MIN_POSITIVE],
                integer: vec![-7, 2],
                boolean: vec![true, false],
            },
            model: vec![std::f64::consts::PI; 19],
        };
        let b = s.to_bytes();
        assert_eq!(Snapshot::from_bytes(&b).unwrap(), s);
        assert!(Snapshot::from_bytes(&b[..b.len() - 1]).is_err());
        let mut bad = b.clone();
        bad[0] = b'X';
        assert!(Snapshot::from_bytes(&bad).is_err());
    }
}
