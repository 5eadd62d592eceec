//! Every public entry point that takes an [`InstructionSet`] by name is
//! called with each one, whether or not this CPU has it: the instruction set
//! is only a choice to narrow to, so asking for one the CPU lacks runs the
//! widest it has (never code compiled for instructions it lacks), and every
//! choice draws the same bits. The entry points that run lane code take a
//! [`Cpu`], which only detection makes, so they need no such test.

use lightlab::bench::{measure_with, Case};
use lightlab::render::{Cpu, InstructionSet, Renderer};
use lightlab::scene::{LightingModel, Scene, ShadingModel};
use lightlab::RenderOptions;

/// The instruction set a request for `isa` may run on this CPU.
fn expected(isa: InstructionSet) -> InstructionSet {
    isa.min(Cpu::detect().isa())
}

fn options(shading: ShadingModel, lighting: LightingModel) -> RenderOptions {
    RenderOptions {
        shading: Some(shading),
        lighting: Some(lighting),
        ..RenderOptions::sized(96, 72)
    }
}

#[test]
fn the_renderer_runs_each_requested_instruction_set_or_the_widest_the_cpu_has() {
    let scene = Scene::default();
    for shading in ShadingModel::ALL {
        for lighting in [LightingModel::Lambert, LightingModel::Ggx] {
            let o = options(shading, lighting);
            let mut baseline = Renderer::new();
            assert_eq!(
                baseline.set_instruction_set(InstructionSet::Baseline),
                InstructionSet::Baseline
            );
            let want = baseline.render(&scene, &o).unwrap().data.clone();
            for isa in InstructionSet::ALL {
                let mut r = Renderer::new();
                assert_eq!(r.set_instruction_set(isa), expected(isa), "{isa:?}");
                assert_eq!(r.instruction_set(), expected(isa), "{isa:?}");
                let got = r.render(&scene, &o).unwrap().data.clone();
                assert!(got == want, "{isa:?} {shading:?} {lighting:?}");
                let png = r.render_png(&scene, &o).unwrap();
                assert!(png.starts_with(b"\x89PNG"), "{isa:?}");
            }
        }
    }
}

#[test]
fn the_benchmark_measures_each_requested_instruction_set_or_the_widest_the_cpu_has() {
    let case = Case {
        name: "default".to_string(),
        scene: Scene::default(),
        options: options(ShadingModel::Phong, LightingModel::BlinnPhong),
    };
    for isa in InstructionSet::ALL {
        let m = measure_with(&case, 0, 1, isa).unwrap();
        assert_eq!(m.instruction_set, expected(isa).name(), "{isa:?}");
        assert!(m.drawn > 0, "{isa:?}");
    }
}

#[test]
fn a_cpu_is_made_only_of_instruction_sets_this_cpu_has() {
    let best = Cpu::detect().isa();
    for isa in InstructionSet::ALL {
        assert_eq!(Cpu::with(isa).map(Cpu::isa), (isa <= best).then_some(isa));
        assert_eq!(Cpu::detect().narrowed(isa).isa(), expected(isa));
    }
    assert_eq!(Cpu::baseline().isa(), InstructionSet::Baseline);
    let all: Vec<_> = Cpu::available().map(Cpu::isa).collect();
    let want: Vec<_> = InstructionSet::ALL
        .into_iter()
        .filter(|&isa| isa <= best)
        .collect();
    assert_eq!(all, want);
}
