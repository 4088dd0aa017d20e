//! Degree engine benchmarks (targets of issue 4): all fold-1 twisted basic degrees of the UAV group
//! S4 × Z2 including lattice and character table (< 50 ms); all basic and fold-1 twisted basic
//! degrees of S5 × Z2 (< 2 s); one product in A(S5 × Z2) by marks (microseconds).

use criterion::{criterion_group, criterion_main, Criterion};
use hopfcert::degree::report::GroupDegrees;
use std::hint::black_box;

const UAV: &str = "gens:(1,5,3,6);(2,6,4,5);(7,8)";

fn all_twisted(spec: &str) -> usize {
    let g = GroupDegrees::from_spec(spec).unwrap();
    (0..g.characters.characters.len())
        .map(|k| g.twisted(k, 1).unwrap().terms().len())
        .sum()
}

fn all_basic_and_twisted(spec: &str) -> usize {
    let g = GroupDegrees::from_spec(spec).unwrap();
    let n = g.characters.characters.len();
    let b: usize = (0..n).map(|k| g.basic(k).unwrap().terms().len()).sum();
    b + (0..n)
        .map(|k| g.twisted(k, 1).unwrap().terms().len())
        .sum::<usize>()
}

fn benches(c: &mut Criterion) {
    c.bench_function("uav_s4xz2_all_fold1_twisted_incl_lattice", |b| {
        b.iter(|| black_box(all_twisted(black_box(UAV))))
    });
    let mut slow = c.benchmark_group("slow");
    slow.sample_size(10);
    slow.bench_function("s5xz2_all_basic_and_fold1_twisted_incl_lattice", |b| {
        b.iter(|| black_box(all_basic_and_twisted(black_box("S5xZ2"))))
    });
    slow.finish();
    let g = GroupDegrees::from_spec("S5xZ2").unwrap();
    let n = g.characters.characters.len();
    let degs: Vec<_> = (0..n).map(|k| g.basic(k).unwrap()).collect();
    let ring = &g.engine.ring;
    c.bench_function("s5xz2_burnside_product_by_marks", |b| {
        b.iter(|| black_box(ring.mul(black_box(&degs[3]), black_box(&degs[5])).unwrap()))
    });
    c.bench_function("s5xz2_product_of_all_basic_degrees", |b| {
        b.iter(|| {
            let mut p = ring.unit();
            for d in &degs {
                p = ring.mul(&p, d).unwrap();
            }
            black_box(p)
        })
    });
}

criterion_group!(degree, benches);
criterion_main!(degree);
