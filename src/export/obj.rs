//! The scene's meshes as Wavefront OBJ: the triangles the renderer draws,
//! with the vertex normals of `docs/MODELS.md#normals-and-shading`, one
//! `o` per object and per wall of the room when it is drawn, and a `.mtl`
//! with each surface's colours.

use crate::lighting::params::Param;
use std::fmt::Write;

use super::mesh::surface_name;
use super::Export;

/// The OBJ text (naming `mtl_file`) and the MTL text.
pub fn files(e: &Export, mtl_file: &str) -> (String, String) {
    let g = &e.geometry;
    let mut obj = String::new();
    let mut mtl = String::new();
    let d = e.spec.lighting.descriptor();
    let _ = writeln!(
        obj,
        "# lightlab export: the meshes of {} as lightlab draws them ({} triangles).\n\
         # Positions in world space; vn are the vertex normals (docs/MODELS.md#normals-and-shading).\nmtllib {mtl_file}",
        e.source,
        e.triangles()
    );
    let _ = writeln!(
        mtl,
        "# lightlab export: the colours of {} (Ka = ka·Cb, Kd = Cb, Ks = ks·Cs, Ns = alpha; docs/MODELS.md#parameters, as {} reads them).",
        e.source, d.title
    );
    let mut next = 0usize;
    for (i, (s, m)) in g.surfaces.iter().zip(&e.materials).enumerate() {
        let name = surface_name(e.scene(), s.kind);
        let _ = writeln!(obj, "o {name}");
        let start = s.first_vertex as usize;
        let count = s.mesh.positions.len();
        for v in start..start + count {
            let p = g.positions[v];
            let _ = writeln!(obj, "v {} {} {}", p.x, p.y, p.z);
        }
        for v in start..start + count {
            let n = g.normals[v];
            let _ = writeln!(obj, "vn {} {} {}", n.x, n.y, n.z);
        }
        let _ = writeln!(obj, "usemtl {name}");
        for t in g.triangles.iter().filter(|t| t.surface as usize == i) {
            // OBJ counts from 1 across the whole file.
            let k = t.v.map(|v| v as usize - start + next + 1);
            let _ = writeln!(obj, "f {0}//{0} {1}//{1} {2}//{2}", k[0], k[1], k[2]);
        }
        next += count;
        let ka = m.colour(Param::BaseColour) * m.number(Param::Ka);
        let ks = m.colour(Param::SpecColour) * m.number(Param::Ks);
        let _ = writeln!(
            mtl,
            "newmtl {name}\nKa {} {} {}\nKd {} {} {}\nKs {} {} {}\nNs {}\n",
            ka.x,
            ka.y,
            ka.z,
            m.colour(Param::BaseColour).x,
            m.colour(Param::BaseColour).y,
            m.colour(Param::BaseColour).z,
            ks.x,
            ks.y,
            ks.z,
            m.integer(Param::Alpha)
        );
    }
    (obj, mtl)
}
