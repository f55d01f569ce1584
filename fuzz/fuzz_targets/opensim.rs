//! OpenSim .mot/.sto reader on arbitrary bytes, then the ground-reaction extraction a trial runs.
#![no_main]
use copzmp::io::opensim::{OpenSimAxes, StorageTable};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    if let Ok(t) = StorageTable::parse("fuzz.mot", &String::from_utf8_lossy(data)) {
        let _ = t.ground_reaction("", OpenSimAxes::YUp);
        let _ = t.ground_reaction("1_", OpenSimAxes::Lab);
    }
});
