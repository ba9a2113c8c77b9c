// Tells the C ABI test which target it runs on, so the `cc` crate can pick the compiler,
// and gives the shared library the SONAME `libsunsafepoint.so.MAJOR` that C users link
// against, so a compatible release can replace it without relinking.
fn main() {
    println!("cargo:rustc-env=TARGET_TRIPLE={}", std::env::var("TARGET").unwrap());
    let family = std::env::var("CARGO_CFG_TARGET_FAMILY").unwrap_or_default();
    let vendor = std::env::var("CARGO_CFG_TARGET_VENDOR").unwrap_or_default();
    if family.split(',').any(|f| f == "unix") && vendor != "apple" {
        let major = std::env::var("CARGO_PKG_VERSION_MAJOR").unwrap();
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libsunsafepoint.so.{major}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
