//! The optimiser's random number generator: xoshiro256++ (Blackman & Vigna, "Scrambled linear
//! pseudorandom number generators", ACM TOMS 2021) seeded through SplitMix64 (Steele, Lea & Flood 2014),
//! written here so the crate needs no RNG dependency and the stream is fixed forever (a dependency
//! update can never change a published run).
//!
//! Reproducibility and resume rest on **one independent stream per generation**: the stream of
//! generation `g` is a pure function of `(seed, g)` ([`Rng::for_generation`]). Generation `g`'s offspring
//! therefore depend only on the surviving population of generation `g - 1` and `(seed, g)`, so a run can
//! be resumed from its saved history by replaying the (deterministic) survival step: no RNG state has to be
//! saved.

/// xoshiro256++ state (256 bits). Not cryptographic; period 2^256 - 1.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Rng {
    s: [u64; 4],
}

/// One SplitMix64 step: advances `state` and returns the next output.
fn splitmix64(state: &mut u64) -> u64 {
    *state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *state;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

impl Rng {
    /// A generator whose 256-bit state is filled from `seed` by SplitMix64 (never all zero).
    pub fn from_seed(seed: u64) -> Self {
        let mut sm = seed;
        let s = [splitmix64(&mut sm), splitmix64(&mut sm), splitmix64(&mut sm), splitmix64(&mut sm)];
        Rng { s }
    }

    /// The independent stream of generation `generation` of a run with seed `seed` (generation 0 is the
    /// initial sampling). The two numbers are mixed by SplitMix64 before seeding, so neighbouring seeds and
    /// generations give unrelated streams.
    pub fn for_generation(seed: u64, generation: usize) -> Self {
        let mut sm = seed;
        let a = splitmix64(&mut sm);
        let mut sm2 = a ^ (generation as u64).wrapping_mul(0xD1B5_4A32_D192_ED03);
        Rng::from_seed(splitmix64(&mut sm2))
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let s = &mut self.s;
        let result = s[0].wrapping_add(s[3]).rotate_left(23).wrapping_add(s[0]);
        let t = s[1] << 17;
        s[2] ^= s[0];
        s[3] ^= s[1];
        s[1] ^= s[2];
        s[0] ^= s[3];
        s[2] ^= t;
        s[3] = s[3].rotate_left(45);
        result
    }

    /// A uniform number in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform integer in `0..n` (`n > 0`), unbiased (Lemire's multiply-and-reject, ACM TOMACS 2019).
    pub fn below(&mut self, n: usize) -> usize {
        debug_assert!(n > 0);
        let n = n as u64;
        loop {
            let m = (self.next_u64() as u128) * (n as u128);
            let low = m as u64;
            if low >= n.wrapping_neg() % n {
                return (m >> 64) as usize;
            }
        }
    }

    /// A uniformly random permutation of `0..n` (Fisher–Yates).
    pub fn permutation(&mut self, n: usize) -> Vec<usize> {
        let mut p: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            let j = self.below(i + 1);
            p.swap(i, j);
        }
        p
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix_matches_reference_vector() {
        // Reference outputs of SplitMix64 from state 0 (Vigna's splitmix64.c).
        let mut s = 0u64;
        assert_eq!(splitmix64(&mut s), 0xE220_A839_7B1D_CDAF);
        assert_eq!(splitmix64(&mut s), 0x6E78_9E6A_A1B9_65F4);
    }

    #[test]
    fn xoshiro_matches_reference_vector() {
        // xoshiro256++ from state {1, 2, 3, 4}: first outputs of Vigna's xoshiro256plusplus.c.
        let mut r = Rng { s: [1, 2, 3, 4] };
        assert_eq!(r.next_u64(), 41943041);
        assert_eq!(r.next_u64(), 58720359);
        assert_eq!(r.next_u64(), 3588806011781223);
    }

    #[test]
    fn uniform_is_in_unit_interval_with_mean_one_half() {
        let mut r = Rng::from_seed(7);
        let n = 100_000;
        let mut sum = 0.0;
        for _ in 0..n {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            sum += u;
        }
        assert!((sum / n as f64 - 0.5).abs() < 0.005);
    }

    #[test]
    fn below_is_uniform_and_permutation_is_a_permutation() {
        let mut r = Rng::from_seed(3);
        let mut counts = [0usize; 7];
        for _ in 0..70_000 {
            counts[r.below(7)] += 1;
        }
        assert!(counts.iter().all(|&c| (9_300..10_700).contains(&c)), "{counts:?}");
        let mut p = r.permutation(50);
        p.sort_unstable();
        assert_eq!(p, (0..50).collect::<Vec<_>>());
    }

    #[test]
    fn generation_streams_are_reproducible_and_distinct() {
        let a = Rng::for_generation(1, 5).next_u64();
        assert_eq!(a, Rng::for_generation(1, 5).next_u64());
        assert_ne!(a, Rng::for_generation(1, 6).next_u64());
        assert_ne!(a, Rng::for_generation(2, 5).next_u64());
    }
}
