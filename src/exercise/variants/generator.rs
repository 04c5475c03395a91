//! The variant generator: SplitMix64, written out here so that a seed gives the same
//! numbers on every machine and in every version of shadelab (no crate's RNG stream, which
//! may change).
//!
//! In: a seed (a `u64`; a text that is not a number is hashed with FNV-1a, 64-bit).
//! Out: [`SplitMix64`]: `next()` is Steele, Lea and Flood's SplitMix64 (the generator Java's
//! `SplittableRandom` uses); [`SplitMix64::below`] an unbiased index in `0..n` by rejection.
//!
//! The specification, complete (`exercises/README.md` repeats it):
//! ```text
//! state ← seed
//! next():  state ← state + 0x9E3779B97F4A7C15 (mod 2⁶⁴)
//!          z ← state
//!          z ← (z ⊕ (z ≫ 30)) · 0xBF58476D1CE4E5B9 (mod 2⁶⁴)
//!          z ← (z ⊕ (z ≫ 27)) · 0x94D049BB133111EB (mod 2⁶⁴)
//!          return z ⊕ (z ≫ 31)
//! below(n): t ← (2⁶⁴ − n) mod n;  repeat x ← next() until x ≥ t;  return x mod n
//! seed of a text: FNV-1a 64 of its UTF-8 bytes (offset 0xcbf29ce484222325, prime 0x100000001b3)
//! ```

/// SplitMix64.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    pub fn new(seed: u64) -> SplitMix64 {
        SplitMix64 { state: seed }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// An index in `0..n` (`n ≥ 1`), every one equally likely.
    pub fn below(&mut self, n: u64) -> u64 {
        assert!(n > 0, "below(0)");
        // t = 2^64 mod n: the values below t would make some indices more likely
        let t = n.wrapping_neg() % n;
        loop {
            let x = self.next_u64();
            if x >= t {
                return x % n;
            }
        }
    }
}

/// FNV-1a (64-bit) of `text`'s bytes.
pub fn fnv1a(text: &str) -> u64 {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in text.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    hash
}

/// A seed as written: a whole number 0 … 2⁶⁴ − 1, or any other text (hashed).
pub fn seed_of(text: &str) -> u64 {
    let text = text.trim();
    text.parse::<u64>().unwrap_or_else(|_| fnv1a(text))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_published_reference_outputs() {
        // The reference values of the C implementation (Vigna's splitmix64.c) from seed 0
        let mut g = SplitMix64::new(0);
        assert_eq!(g.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(g.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(g.next_u64(), 0x06c4_5d18_8009_454f);
        let mut g = SplitMix64::new(1234567);
        assert_eq!(g.next_u64(), 6457827717110365317);
        assert_eq!(g.next_u64(), 3203168211198807973);
    }

    #[test]
    fn below_covers_every_index_and_nothing_else() {
        let mut g = SplitMix64::new(7);
        let mut seen = [0usize; 5];
        for _ in 0..5000 {
            seen[g.below(5) as usize] += 1;
        }
        assert!(seen.iter().all(|&c| (900..1100).contains(&c)), "{seen:?}");
        assert_eq!(SplitMix64::new(3).below(1), 0);
    }

    #[test]
    fn seeds_are_numbers_or_hashed_names() {
        assert_eq!(seed_of("42"), 42);
        assert_eq!(seed_of(" 42 "), 42);
        assert_eq!(seed_of(""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(seed_of("a"), 0xaf63_dc4c_8601_ec8c);
        assert_ne!(seed_of("ada"), seed_of("bob"));
    }
}
