//! The run digest: a 64-bit fingerprint of everything a run produced, computed while it goes,
//! so that two targets (x86_64, wasm32, a Cortex-M) can show that they agree bit for bit by
//! printing one line.
//!
//! FNV-1a 64 (offset basis 0xcbf29ce484222325, prime 0x100000001b3) over the little-endian
//! bytes of f64 values, in this order:
//!
//! 1. every trajectory sample as it is produced (at the sample interval, and the extra samples at
//!    an impact and at the end; before any thinning of a stored buffer), each as its fields in
//!    the order of [`crate::run::Sample::FIELDS`] (the phase as 0.0 or 1.0);
//! 2. the run's figures in the order of [`crate::run::RunResult::digest_figures`]; an absent
//!    figure contributes the eight bytes 0xff.
//!
//! Printed as `digest <16 lowercase hex digits>`.

/// FNV-1a 64 offset basis.
pub const FNV_OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
/// FNV-1a 64 prime.
pub const FNV_PRIME: u64 = 0x0100_0000_01b3;

/// A running FNV-1a 64 hash.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Digest(u64);

impl Default for Digest {
    fn default() -> Self {
        Digest(FNV_OFFSET_BASIS)
    }
}

impl Digest {
    /// A fresh hash.
    pub fn new() -> Digest {
        Digest::default()
    }

    /// Folds in `bytes`.
    pub fn write_bytes(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= b as u64;
            self.0 = self.0.wrapping_mul(FNV_PRIME);
        }
    }

    /// Folds in the little-endian bytes of `v`.
    pub fn write_f64(&mut self, v: f64) {
        self.write_bytes(&v.to_le_bytes());
    }

    /// Folds in an optional figure (absent: eight bytes 0xff).
    pub fn write_option(&mut self, v: Option<f64>) {
        match v {
            Some(v) => self.write_f64(v),
            None => self.write_bytes(&[0xff; 8]),
        }
    }

    /// The hash so far.
    pub fn value(&self) -> u64 {
        self.0
    }

    /// The hash as 16 lowercase hex digits.
    pub fn hex(&self) -> [u8; 16] {
        hex16(self.0)
    }
}

/// 16 lowercase hex digits of `v`, most significant first.
pub fn hex16(v: u64) -> [u8; 16] {
    let mut out = [0u8; 16];
    for (i, o) in out.iter_mut().enumerate() {
        let nibble = ((v >> (60 - 4 * i)) & 0xf) as u8;
        *o = if nibble < 10 {
            b'0' + nibble
        } else {
            b'a' + nibble - 10
        };
    }
    out
}
