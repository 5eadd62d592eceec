//! The body of `POST /api/render`, as arbitrary bytes, through the lab's own
//! handlers (`lightlab::lab::Responder`); see `lightlab_fuzz::check_lab`
//! for what every answer must be.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightlab_fuzz::{check_lab, Endpoint};

fuzz_target!(|body: &[u8]| {
    check_lab(Endpoint::Render, body);
});
