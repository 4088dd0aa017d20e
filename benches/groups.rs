//! Benchmarks of the finite group stage against the targets:
//! all classes of subgroups, normalizers and marks of S5×Z2 in < 0.3 s and of S6 in < 2 s;
//! the character table of a group of order ≤ 2000 in < 1 s.

use criterion::{criterion_group, criterion_main, Criterion};
use hopfcert::groups::{parse_group_spec, CharacterTable, Lattice};
use std::hint::black_box;

fn lattice(c: &mut Criterion) {
    let mut grp = c.benchmark_group("lattice");
    grp.sample_size(10);
    for spec in ["S4xZ2", "S5xZ2", "S6", "D12xZ2"] {
        grp.bench_function(spec, |b| {
            b.iter(|| {
                let g = parse_group_spec(spec).unwrap();
                let l = Lattice::new(&g);
                black_box(l.table_of_marks())
            })
        });
    }
    grp.finish();
}

fn characters(c: &mut Criterion) {
    let mut grp = c.benchmark_group("characters");
    grp.sample_size(10);
    for spec in [
        "S4xZ2",
        "S5xZ2",
        "S6",
        "S4xS4xZ2",
        "A5xA4xZ2",
        "D100",
        "D250",
        "D250xZ2",
        "D1000",
        "D999",
        "D500xZ2",
        "Z200",
        "Z1000",
        "Z1999",
        "Z2xZ1000",
        "Z5xZ5xZ5xZ2",
        "Z2xZ2xZ2xZ2xZ2xZ2xZ2xZ2xZ2xZ2",
    ] {
        grp.bench_function(spec, |b| {
            b.iter(|| {
                let g = parse_group_spec(spec).unwrap();
                black_box(CharacterTable::new(&g).unwrap())
            })
        });
    }
    grp.finish();
}

criterion_group!(benches, lattice, characters);
criterion_main!(benches);
