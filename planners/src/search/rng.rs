//! The random numbers of Fast Downward's `type_based` open list, drawn
//! as Fast Downward draws them so that a seeded search expands the same
//! states: the 32-bit Mersenne Twister (`std::mt19937`, Matsumoto and
//! Nishimura 1998) and `std::uniform_int_distribution<int>(0, n - 1)` as
//! GNU libstdc++ (version 11 and later, which builds the Fast Downward
//! releases) computes it: Lemire's multiply-and-reject method on one
//! 32-bit draw ("Fast Random Integer Generation in an Interval", 2019).
//!
//! `random_seed=-1` selects Fast Downward's global generator, seeded with
//! 2011 when a component first asks for it ([`FD_GLOBAL_SEED`]).

/// The seed of Fast Downward's global random number generator
/// (`utils::get_rng(-1)`).
pub(crate) const FD_GLOBAL_SEED: u32 = 2011;

const N: usize = 624;
const M: usize = 397;

/// `std::mt19937`.
#[derive(Clone)]
pub(crate) struct Mt19937 {
    state: Box<[u32; N]>,
    index: usize,
}

impl std::fmt::Debug for Mt19937 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Mt19937 {{ index: {} }}", self.index)
    }
}

impl Mt19937 {
    /// The generator after `std::mt19937::seed(seed)`.
    pub(crate) fn new(seed: u32) -> Mt19937 {
        let mut state = Box::new([0u32; N]);
        state[0] = seed;
        for i in 1..N {
            let prev = state[i - 1];
            state[i] = 1_812_433_253u32
                .wrapping_mul(prev ^ (prev >> 30))
                .wrapping_add(i as u32);
        }
        Mt19937 { state, index: N }
    }

    fn twist(&mut self) {
        for i in 0..N {
            let y = (self.state[i] & 0x8000_0000) | (self.state[(i + 1) % N] & 0x7fff_ffff);
            let mut next = self.state[(i + M) % N] ^ (y >> 1);
            if y & 1 != 0 {
                next ^= 0x9908_b0df;
            }
            self.state[i] = next;
        }
        self.index = 0;
    }

    /// The next 32-bit output.
    pub(crate) fn next_u32(&mut self) -> u32 {
        if self.index >= N {
            self.twist();
        }
        let mut y = self.state[self.index];
        self.index += 1;
        y ^= y >> 11;
        y ^= (y << 7) & 0x9d2c_5680;
        y ^= (y << 15) & 0xefc6_0000;
        y ^ (y >> 18)
    }

    /// A uniform integer in `0..bound` (`bound` at least 1), as libstdc++'s
    /// `uniform_int_distribution<int>(0, bound - 1)` draws it: always at
    /// least one draw, even when `bound` is 1.
    pub(crate) fn below(&mut self, bound: u32) -> u32 {
        debug_assert!(bound > 0);
        let range = u64::from(bound);
        let mut product = u64::from(self.next_u32()) * range;
        let mut low = product as u32;
        if low < bound {
            let threshold = bound.wrapping_neg() % bound;
            while low < threshold {
                product = u64::from(self.next_u32()) * range;
                low = product as u32;
            }
        }
        (product >> 32) as u32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mersenne_twister_matches_the_reference_outputs() {
        // The C++ standard requires the 10000th output of a
        // default-constructed std::mt19937 (seed 5489) to be 4123659995.
        let mut mt = Mt19937::new(5489);
        let first = mt.next_u32();
        assert_eq!(first, 3_499_211_612);
        for _ in 1..9999 {
            mt.next_u32();
        }
        assert_eq!(mt.next_u32(), 4_123_659_995);
    }

    #[test]
    fn below_stays_in_range_and_draws_once_for_one() {
        let mut a = Mt19937::new(FD_GLOBAL_SEED);
        let mut b = a.clone();
        assert_eq!(a.below(1), 0);
        b.next_u32();
        assert_eq!(a.next_u32(), b.next_u32(), "below(1) used one draw");
        for bound in [2u32, 3, 7, 1000, u32::MAX] {
            for _ in 0..100 {
                assert!(a.below(bound) < bound);
            }
        }
        // Multiply-shift: a draw x maps to floor(x * n / 2^32).
        let mut c = Mt19937::new(7);
        let mut d = c.clone();
        let x = d.next_u32();
        assert_eq!(c.below(10), ((u64::from(x) * 10) >> 32) as u32);
    }
}
