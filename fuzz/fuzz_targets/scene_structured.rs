//! The scene reader on generated scene files: the format's own keys and
//! names, numbers at and past the rules' bounds, comments, trailing commas,
//! any key case, duplicate keys and wrong types.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightlab_fuzz::scene_text::SceneText;

fuzz_target!(|scene: SceneText| {
    lightlab_fuzz::check_scene_text(&scene.text());
});
