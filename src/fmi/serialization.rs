//! The serialized FMU state: an explicit, versioned, checksummed byte format.
//!
//! Layout (all integers little-endian):
//! ```text
//! magic    8 bytes  "RBFMUST\0"
//! version  u32      FORMAT_VERSION
//! guid     u32 length + UTF-8 bytes (the model's GUID: a state of another model is refused)
//! length   u64      payload length
//! payload  bytes    written by the instance and the model through StateWriter
//! crc32    u32      CRC-32 (IEEE) of every byte before it
//! ```
//! Unlike a memory copy of the instance, it stays valid across processes and builds of the
//! same interface, and a truncated or corrupted buffer is detected and refused.

const MAGIC: &[u8; 8] = b"RBFMUST\0";
/// Bump when the payload layout of any model changes.
pub const FORMAT_VERSION: u32 = 1;

/// Appends typed fields to a payload.
#[derive(Default, Debug)]
pub struct StateWriter {
    buf: Vec<u8>,
}

impl StateWriter {
    pub fn new() -> Self {
        Self::default()
    }

    pub fn f64(&mut self, v: f64) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    pub fn u32(&mut self, v: u32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    pub fn i32(&mut self, v: i32) {
        self.buf.extend_from_slice(&v.to_le_bytes());
    }

    pub fn bool(&mut self, v: bool) {
        self.buf.push(u8::from(v));
    }

    pub fn f64s(&mut self, v: &[f64]) {
        self.u32(v.len() as u32);
        for x in v {
            self.f64(*x);
        }
    }

    pub fn into_payload(self) -> Vec<u8> {
        self.buf
    }
}

/// One direction of a model's state encoding. A model declares its layout once, as one walk over
/// its fields in order with a `StateCodec`; [`StateWriter`] runs the walk to write each field, and
/// [`StateReader`] runs the same walk to read each field back into place, so the two directions
/// cannot disagree.
pub trait StateCodec {
    /// Writing cannot fail ([`std::convert::Infallible`]); reading refuses a damaged payload.
    type Error;
    fn f64_field(&mut self, v: &mut f64) -> Result<(), Self::Error>;
    fn u32_field(&mut self, v: &mut u32) -> Result<(), Self::Error>;
    /// A length-prefixed array of exactly `v.len()` values.
    fn f64_array(&mut self, v: &mut [f64]) -> Result<(), Self::Error>;
    /// A length-prefixed array of `len` values, a length known only from an earlier field; read,
    /// it replaces `v`.
    fn f64_vec(&mut self, v: &mut Vec<f64>, len: usize) -> Result<(), Self::Error>;
}

impl StateCodec for StateWriter {
    type Error = std::convert::Infallible;

    fn f64_field(&mut self, v: &mut f64) -> Result<(), Self::Error> {
        self.f64(*v);
        Ok(())
    }

    fn u32_field(&mut self, v: &mut u32) -> Result<(), Self::Error> {
        self.u32(*v);
        Ok(())
    }

    fn f64_array(&mut self, v: &mut [f64]) -> Result<(), Self::Error> {
        self.f64s(v);
        Ok(())
    }

    fn f64_vec(&mut self, v: &mut Vec<f64>, len: usize) -> Result<(), Self::Error> {
        debug_assert_eq!(v.len(), len, "the length field disagrees with the array");
        self.f64s(v);
        Ok(())
    }
}

impl StateCodec for StateReader<'_> {
    type Error = String;

    fn f64_field(&mut self, v: &mut f64) -> Result<(), String> {
        *v = self.f64()?;
        Ok(())
    }

    fn u32_field(&mut self, v: &mut u32) -> Result<(), String> {
        *v = self.u32()?;
        Ok(())
    }

    fn f64_array(&mut self, v: &mut [f64]) -> Result<(), String> {
        v.copy_from_slice(&self.f64s(v.len())?);
        Ok(())
    }

    fn f64_vec(&mut self, v: &mut Vec<f64>, len: usize) -> Result<(), String> {
        *v = self.f64s(len)?;
        Ok(())
    }
}

/// Reads typed fields back, refusing to read past the end.
#[derive(Debug)]
pub struct StateReader<'a> {
    buf: &'a [u8],
    pos: usize,
}

impl<'a> StateReader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        StateReader { buf, pos: 0 }
    }

    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .pos
            .checked_add(n)
            .filter(|&e| e <= self.buf.len())
            .ok_or_else(|| "serialized FMU state ends early".to_string())?;
        let s = &self.buf[self.pos..end];
        self.pos = end;
        Ok(s)
    }

    pub fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }

    pub fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }

    pub fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }

    pub fn bool(&mut self) -> Result<bool, String> {
        match self.take(1)?[0] {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "serialized FMU state holds {b} where a Boolean belongs"
            )),
        }
    }

    /// A length-prefixed f64 array, expected to have `expected` elements.
    pub fn f64s(&mut self, expected: usize) -> Result<Vec<f64>, String> {
        let n = self.u32()? as usize;
        if n != expected {
            return Err(format!(
                "serialized FMU state holds {n} values where {expected} belong"
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }

    /// Fails unless every byte was read.
    pub fn finish(&self) -> Result<(), String> {
        if self.pos == self.buf.len() {
            Ok(())
        } else {
            Err(format!(
                "serialized FMU state has {} unread bytes",
                self.buf.len() - self.pos
            ))
        }
    }
}

/// Wraps a payload into the framed, checksummed format.
pub fn frame(guid: &str, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + guid.len() + 32);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// Checks the frame and returns the payload; every failure says what is wrong.
pub fn unframe<'a>(guid: &str, bytes: &'a [u8]) -> Result<&'a [u8], String> {
    if bytes.len() < MAGIC.len() + 4 + 4 + 8 + 4 {
        return Err(format!(
            "serialized FMU state is {} bytes, too short to be one",
            bytes.len()
        ));
    }
    let (body, crc) = bytes.split_at(bytes.len() - 4);
    let mut r = StateReader::new(body);
    if r.take(8)? != MAGIC {
        return Err("serialized FMU state does not start with the RotorBlade marker".into());
    }
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "serialized FMU state has format version {version}; this binary reads version {FORMAT_VERSION}"
        ));
    }
    let n = r.u32()? as usize;
    let their_guid = r.take(n)?;
    let len = usize::try_from(r.u64()?).map_err(|_| "payload length overflows".to_string())?;
    let payload = r.take(len)?;
    r.finish()?;
    if crc32fast::hash(body) != u32::from_le_bytes(crc.try_into().unwrap()) {
        return Err("serialized FMU state fails its checksum (corrupted)".into());
    }
    if their_guid != guid.as_bytes() {
        return Err(format!(
            "serialized FMU state belongs to model {}, not to this one ({guid})",
            String::from_utf8_lossy(their_guid)
        ));
    }
    Ok(payload)
}

impl StateReader<'_> {
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Vec<u8> {
        let mut w = StateWriter::new();
        w.f64(1.5);
        w.bool(true);
        w.f64s(&[1.0, 2.0]);
        frame("{guid}", &w.into_payload())
    }

    #[test]
    fn round_trip() {
        let bytes = sample();
        let payload = unframe("{guid}", &bytes).unwrap();
        let mut r = StateReader::new(payload);
        assert_eq!(r.f64().unwrap(), 1.5);
        assert!(r.bool().unwrap());
        assert_eq!(r.f64s(2).unwrap(), vec![1.0, 2.0]);
        r.finish().unwrap();
    }

    #[test]
    fn every_truncation_is_refused() {
        let bytes = sample();
        for n in 0..bytes.len() {
            assert!(
                unframe("{guid}", &bytes[..n]).is_err(),
                "length {n} accepted"
            );
        }
    }

    #[test]
    fn every_single_bit_flip_is_refused() {
        let bytes = sample();
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(unframe("{guid}", &b).is_err(), "flip {i}:{bit} accepted");
            }
        }
    }

    #[test]
    fn another_models_state_is_refused() {
        let e = unframe("{other}", &sample()).unwrap_err();
        assert!(e.contains("belongs to model"), "{e}");
    }
}
