//! The derivation `lightlab explain` prints: a quantity whose formula is
//! its own name (N·V) is said once, with its value, never as "N·V = N·V".

use lightlab::explain::{derivation, explain_rendered};
use lightlab::render::Renderer;
use lightlab::scene::{LightingModel, Scene};
use lightlab::RenderOptions;

#[test]
fn a_quantity_named_by_its_formula_is_said_once() {
    let scene = Scene::default();
    let (w, h) = (64, 48);
    let mut seen = Vec::new();
    for lighting in LightingModel::ALL {
        let opts = RenderOptions {
            lighting: Some(lighting),
            ..RenderOptions::sized(w, h)
        };
        let mut r = Renderer::new();
        r.render(&scene, &opts).unwrap();
        let e = explain_rendered(&r, &scene, &opts, w / 2, h / 2).unwrap();
        let text = derivation(&e);
        for q in e
            .evaluations
            .iter()
            .flat_map(|ev| &ev.lights)
            .flat_map(|c| &c.quantities)
        {
            let tautology = format!("{} = {}   =", q.name, q.formula);
            assert!(
                q.name != q.formula || !text.contains(&tautology),
                "{lighting:?}: {tautology:?} in\n{text}"
            );
            if q.name == q.formula {
                seen.push(lighting);
                assert!(text.contains(&format!("      {} = ", q.name)), "{text}");
            }
        }
    }
    // The models that read N·V as a quantity of their own (docs/MODELS.md).
    for model in [
        LightingModel::CookTorrance,
        LightingModel::Ggx,
        LightingModel::Ward,
        LightingModel::Minnaert,
    ] {
        assert!(seen.contains(&model), "{model:?} lists N·V: {seen:?}");
    }
}
