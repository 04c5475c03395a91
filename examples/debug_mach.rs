use shadelab::render::*;
use shadelab::scene::Scene;
use shadelab::shading::ShadingModel;
use shadelab::analysis::luminance;
fn main() {
    let p = prepare(&Scene::default_scene()).unwrap();
    let fb = render(&p, &RenderOptions::new(ShadingModel::Gouraud)).unwrap().framebuffer;
    for y in 180..190 {
        let mut line = format!("{y}: ");
        for x in 293..301 { line += &format!("{:>3}:{:.5} ", fb.polygons.get(x,y), luminance(fb.get(x,y))); }
        println!("{line}");
    }
    let m = &p.objects[0].mesh;
    for q in [65usize, 81] { println!("{q}: {:?} {:?}", m.polygon(q), m.polygon(q).iter().map(|&v| m.position(v)).collect::<Vec<_>>()); }
}
