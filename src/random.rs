//! The project's one random-number generator: ChaCha8 (`rand_chacha`, value-stable across
//! platforms and releases, wasm32 included), keyed by the user's seed, with an independent
//! stream per purpose (ChaCha's 64-bit stream number), so that adding a stream never changes
//! the values of another. Distributions come from `rand_distr` (which computes with the
//! pure-Rust `libm`, so the same seed gives the same bits on every target).
//!
//! ```
//! use qms::random::{Rng, Stream};
//! let mut a = Rng::new(7, Stream::TestStandThrust { rotor: 1 });
//! let mut b = Rng::new(7, Stream::TestStandThrust { rotor: 1 });
//! assert_eq!(a.standard_normal().to_bits(), b.standard_normal().to_bits());
//! ```

use rand_chacha::ChaCha8Rng;
use rand_core::{Rng as _, SeedableRng};
use rand_distr::{Distribution, StandardNormal, StandardUniform};

/// What a random stream is for. Each purpose has a fixed stream number ([`Stream::id`]),
/// never reused or renumbered: results recorded with a seed stay reproducible.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stream {
    /// The identification test stand's thrust-sensor noise of a rotor (1..4).
    TestStandThrust {
        /// Rotor number.
        rotor: u8,
    },
    /// The identification test stand's moment-sensor noise of a rotor (1..4).
    TestStandMoment {
        /// Rotor number.
        rotor: u8,
    },
    /// Turbulence along a world axis (0 = x, 1 = y, 2 = z).
    Turbulence {
        /// Axis.
        axis: u8,
    },
    /// Noise of one measured quantity the controller sees (numbered by the sensor model).
    SensorNoise {
        /// Measured quantity.
        quantity: u8,
    },
    /// Monte Carlo draws of one axis of a sweep.
    MonteCarlo {
        /// Axis number in the sweep.
        axis: u16,
    },
    /// A learning environment's episode draws (`learning`): the target, the payload and the
    /// randomized disturbances, one index per kind of draw.
    Episode {
        /// What is drawn.
        draw: u8,
    },
}

impl Stream {
    /// The ChaCha stream number: the purpose in the upper bits, its index in the lower.
    pub fn id(self) -> u64 {
        let (purpose, index) = match self {
            Stream::TestStandThrust { rotor } => (1, u64::from(rotor)),
            Stream::TestStandMoment { rotor } => (2, u64::from(rotor)),
            Stream::Turbulence { axis } => (3, u64::from(axis)),
            Stream::SensorNoise { quantity } => (4, u64::from(quantity)),
            Stream::MonteCarlo { axis } => (5, u64::from(axis)),
            Stream::Episode { draw } => (6, u64::from(draw)),
        };
        (purpose << 32) | index
    }
}

/// A seeded random stream. Cloning it copies its position (a snapshot continues exactly).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rng {
    inner: ChaCha8Rng,
}

impl Rng {
    /// The stream `stream` of the generator keyed by `seed` (the key is expanded from the
    /// seed by `rand_core`'s portable `seed_from_u64`).
    pub fn new(seed: u64, stream: Stream) -> Self {
        let mut inner = ChaCha8Rng::seed_from_u64(seed);
        inner.set_stream(stream.id());
        Self { inner }
    }

    /// 64 uniformly random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.inner.next_u64()
    }

    /// Uniform in [0, 1) with 53 random bits.
    pub fn uniform01(&mut self) -> f64 {
        StandardUniform.sample(&mut self.inner)
    }

    /// Uniform in [lo, hi) (`lo` when the range is empty or reversed).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        if !(hi > lo) {
            return lo;
        }
        lo + (hi - lo) * self.uniform01()
    }

    /// A standard normal sample (`rand_distr`'s ziggurat).
    pub fn standard_normal(&mut self) -> f64 {
        StandardNormal.sample(&mut self.inner)
    }

    /// A normal sample with mean `mean` and standard deviation `sd`.
    pub fn normal(&mut self, mean: f64, sd: f64) -> f64 {
        mean + sd * self.standard_normal()
    }
}

/// The streams whose first values are pinned (`tests/random_streams.rs` natively, the wasm
/// check in `crates/wasm-core` in wasm32): seed 7.
pub const PINNED_STREAMS: [Stream; 6] = [
    Stream::TestStandThrust { rotor: 1 },
    Stream::TestStandMoment { rotor: 4 },
    Stream::Turbulence { axis: 0 },
    Stream::Turbulence { axis: 2 },
    Stream::SensorNoise { quantity: 0 },
    Stream::MonteCarlo { axis: 0 },
];

/// The first three `next_u64` of each of [`PINNED_STREAMS`] with seed 7.
pub const PINNED_FIRST_VALUES: [[u64; 3]; 6] = [
    [
        5415330644813947665,
        6595423746345980962,
        2247316393549276142,
    ],
    [
        15032566375356288582,
        3720696533882636829,
        16196921847429717953,
    ],
    [
        855393345211833670,
        16194981705710550970,
        15820881650249658510,
    ],
    [
        940619585952032763,
        9927164648805542440,
        18208586916025274975,
    ],
    [
        8749385252780197717,
        10809632906247347186,
        11440236766659482398,
    ],
    [
        6618113785301626727,
        10044764882437951018,
        17165893332226616403,
    ],
];

/// The first four standard normals of the x turbulence stream with seed 7, as bits.
pub const PINNED_NORMALS: [u64; 4] = [
    13834105397931411790,
    4605937704167402850,
    4607321559572181589,
    13824845085647076925,
];

/// The next two uniforms in [-1, 3) of that stream, as bits.
pub const PINNED_UNIFORMS: [u64; 2] = [13819545790871119712, 13826493206761259168];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn normal_has_unit_variance() {
        let mut n = Rng::new(7, Stream::TestStandThrust { rotor: 1 });
        let xs: Vec<f64> = (0..200_000).map(|_| n.standard_normal()).collect();
        let mean = xs.iter().sum::<f64>() / xs.len() as f64;
        let var = xs.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / xs.len() as f64;
        assert!(
            mean.abs() < 0.01 && (var - 1.0).abs() < 0.01,
            "{mean} {var}"
        );
    }

    #[test]
    fn uniform_stays_in_range() {
        let mut u = Rng::new(3, Stream::MonteCarlo { axis: 0 });
        for _ in 0..10_000 {
            let x = u.uniform(-2.0, 5.0);
            assert!((-2.0..5.0).contains(&x));
        }
        assert_eq!(u.uniform(1.0, 1.0), 1.0);
        assert_eq!(u.uniform(1.0, f64::NAN), 1.0);
    }

    #[test]
    fn stream_ids_are_distinct() {
        let all = [
            Stream::TestStandThrust { rotor: 1 },
            Stream::TestStandMoment { rotor: 1 },
            Stream::Turbulence { axis: 1 },
            Stream::SensorNoise { quantity: 1 },
            Stream::MonteCarlo { axis: 1 },
        ];
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a.id(), b.id());
            }
        }
    }
}
