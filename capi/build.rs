// Gives the shared library the SONAME `libsunsafepoint.so.MAJOR` that C users link against,
// so a compatible release can replace it without relinking (MAJOR: the workspace version).
fn main() {
    let family = std::env::var("CARGO_CFG_TARGET_FAMILY").unwrap_or_default();
    let vendor = std::env::var("CARGO_CFG_TARGET_VENDOR").unwrap_or_default();
    if family.split(',').any(|f| f == "unix") && vendor != "apple" {
        let major = std::env::var("CARGO_PKG_VERSION_MAJOR").expect("Cargo sets the version");
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libsunsafepoint.so.{major}");
    }
    println!("cargo:rerun-if-changed=build.rs");
}
