//! Parsing benchmark of the scene language: 100,000 macro calls in a `#while` loop
//! (`benches/macro-calls.pov`), which `benches/vs_povray.sh` also times against POV-Ray.
//! Run with `cargo bench --bench parse`.

use std::time::Duration;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use povrs::RenderOptions;

fn parse_macro_calls(c: &mut Criterion) {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/macro-calls.pov");
    let text = std::fs::read_to_string(path).expect("benches/macro-calls.pov");
    let mut g = c.benchmark_group("parse");
    g.sample_size(10).measurement_time(Duration::from_secs(10));
    g.throughput(Throughput::Elements(100_000));
    g.bench_function("100k macro calls in #while", |b| {
        b.iter(|| povrs::load_source("macro-calls.pov", &text, &RenderOptions::default()).unwrap())
    });
    g.finish();
}

criterion_group!(benches, parse_macro_calls);
criterion_main!(benches);
