//! The project's random streams: pinned first values (a dependency update can never change
//! results silently), independence of the streams, and the same values on native and wasm32
//! (the wasm side is checked by `e2e/wasm-core.mjs` against the same pinned values).

use qms::random::{Rng, Stream};

/// Every purpose's stream, as `qms::random::pinned_streams` lists them for the wasm check.
fn first_values(seed: u64, stream: Stream) -> [u64; 3] {
    let mut r = Rng::new(seed, stream);
    [r.next_u64(), r.next_u64(), r.next_u64()]
}

#[test]
fn first_values_of_every_stream_are_pinned() {
    let got: Vec<(Stream, [u64; 3])> = qms::random::PINNED_STREAMS
        .iter()
        .map(|&s| (s, first_values(7, s)))
        .collect();
    let want = qms::random::PINNED_FIRST_VALUES;
    for ((stream, values), want) in got.iter().zip(&want) {
        assert_eq!(values, want, "{stream:?}");
    }
    assert_eq!(got.len(), want.len());
}

#[test]
fn distributions_are_pinned_too() {
    let mut r = Rng::new(7, Stream::Turbulence { axis: 0 });
    let normals: Vec<u64> = (0..4).map(|_| r.standard_normal().to_bits()).collect();
    let uniforms: Vec<u64> = (0..2).map(|_| r.uniform(-1.0, 3.0).to_bits()).collect();
    assert_eq!(normals, qms::random::PINNED_NORMALS);
    assert_eq!(uniforms, qms::random::PINNED_UNIFORMS);
}

#[test]
fn streams_are_independent() {
    // Drawing from one stream leaves another's values where they were; streams differ from
    // one another and from the same stream under another seed.
    let alone = first_values(7, Stream::SensorNoise { quantity: 2 });
    let mut other = Rng::new(7, Stream::SensorNoise { quantity: 1 });
    for _ in 0..1000 {
        other.next_u64();
    }
    assert_eq!(first_values(7, Stream::SensorNoise { quantity: 2 }), alone);
    assert_ne!(first_values(7, Stream::SensorNoise { quantity: 1 }), alone);
    assert_ne!(first_values(8, Stream::SensorNoise { quantity: 2 }), alone);
    // A snapshot (clone) continues exactly.
    let mut a = Rng::new(3, Stream::MonteCarlo { axis: 4 });
    a.next_u64();
    let mut b = a.clone();
    assert_eq!(a.standard_normal().to_bits(), b.standard_normal().to_bits());
}
