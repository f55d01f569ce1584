//! C3D trials on arbitrary bytes: the sidecar parser on the text, and the bytes as the C3D file
//! of a plates-only trial (`Trial::from_c3d_data`), with and without a sidecar naming feet.
#![no_main]
use copzmp::io::c3d::C3d;
use copzmp::io::trial::{C3dSidecar, Trial};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("/fuzz/walk.c3d");
    if let Ok(text) = std::str::from_utf8(data) {
        let _ = C3dSidecar::from_str(std::path::Path::new("/fuzz/walk.toml"), text);
    }
    if let Ok(c3d) = C3d::from_bytes(data) {
        let _ = Trial::from_c3d_data(path, &c3d, None);
        let feet = "[feet]\nleft = 1\nright = [2, 3]\n[c3d]\nlength_unit = \"mm\"\n";
        if let Ok(sidecar) = C3dSidecar::from_str(std::path::Path::new("/fuzz/walk.toml"), feet) {
            let _ = Trial::from_c3d_data(path, &c3d, Some(&sidecar));
        }
    }
});
