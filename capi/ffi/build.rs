// Tells the C ABI test (tests/c_abi.rs) which target it runs on, so the `cc` crate can pick
// the compiler.
fn main() {
    println!("cargo:rustc-env=TARGET_TRIPLE={}", std::env::var("TARGET").unwrap());
    println!("cargo:rerun-if-changed=build.rs");
}
