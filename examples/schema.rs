//! Prints the JSON Schema of certificates, generated from the Rust types:
//! `cargo run --example schema > schema/certificate.schema.json` regenerates the committed file
//! (`tests/certificate_schema.rs` fails while the two differ).
fn main() {
    print!(
        "{}",
        hopfcert_certificate::schema::certificate_schema_json()
    );
}
