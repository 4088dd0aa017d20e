fn main() {
    std::process::exit(hopfcert::cli::main());
}
