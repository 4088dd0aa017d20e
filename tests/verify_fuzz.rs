//! `verify` cannot be knocked over by bytes (issue 13 item 7): a deterministic byte mutator over
//! a committed certificate (bytes replaced, deleted, duplicated, digits changed, the text cut
//! short) never makes reading or verifying panic, and an input over the size cap is refused
//! with the limit named, before it is parsed.

use hopfcert::verify::{
    parse_certificate, read_certificate_text, verify_certificate, MAX_CERTIFICATE_BYTES,
};
use rand::{Rng, SeedableRng};

/// One byte-level edit of `base` chosen by `rng`.
fn mutate(base: &[u8], rng: &mut impl Rng) -> Vec<u8> {
    let mut b = base.to_vec();
    let at = rng.gen_range(0..b.len());
    match rng.gen_range(0..6) {
        // a digit becomes another digit (mostly still JSON: reaches the checker)
        0 | 1 => {
            let digits: Vec<usize> = (at..b.len().min(at + 4096))
                .filter(|&i| b[i].is_ascii_digit())
                .collect();
            if let Some(&i) = digits.first() {
                b[i] = b'0' + (b[i] - b'0' + rng.gen_range(1..10)) % 10;
            }
        }
        2 => b[at] = rng.gen(),
        3 => {
            b.remove(at);
        }
        4 => {
            let end = b.len().min(at + rng.gen_range(1..64));
            let piece = b[at..end].to_vec();
            b.splice(at..at, piece);
        }
        _ => b.truncate(at),
    }
    b
}

#[test]
fn byte_mutants_never_panic() {
    let base = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/certificates/uav_octahedron.json"
    ))
    .unwrap();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(13);
    let (mut read, mut verified) = (0, 0);
    for i in 0..160 {
        let bytes = mutate(&base, &mut rng);
        let outcome = std::panic::catch_unwind(|| {
            let text = read_certificate_text(bytes.as_slice()).ok()?;
            let cert = parse_certificate(&text).ok()?;
            Some(verify_certificate(&cert).ok())
        });
        let Ok(outcome) = outcome else {
            panic!("mutant {i} made reading or verify panic");
        };
        if let Some(ok) = outcome {
            read += 1;
            verified += usize::from(ok);
        }
    }
    // the mutator must reach the checker often, and a changed digit is mostly caught
    assert!(read >= 40, "only {read} mutants read back");
    assert!(verified * 2 < read, "{verified} of {read} mutants verified");
}

#[test]
fn input_over_the_cap_is_refused_with_the_limit() {
    use std::io::Read;
    let long = std::io::repeat(b' ').take(MAX_CERTIFICATE_BYTES as u64 + 1);
    let e = read_certificate_text(long).unwrap_err().to_string();
    assert!(e.contains("256 MiB"), "{e}");
    let at_cap = " ".repeat(MAX_CERTIFICATE_BYTES + 1);
    let e = parse_certificate(&at_cap).unwrap_err().to_string();
    assert!(e.contains("limit"), "{e}");
}
