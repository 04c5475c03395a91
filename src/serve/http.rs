//! The routes: the embedded page and assets, and the API, each handler parsing its query into
//! a [`View`] and answering from the library on tokio's blocking pool.
//!
//! In: HTTP requests. Out: PNG, JSON or TOML responses; errors as one-line JSON
//! (`{"error": …, "parameter": …}`) with status 400 (bad parameter), 404 (no such path: only
//! the embedded assets and the API exist, so no request reaches the file system), 413 (upload
//! too large) or 500 (a bug; the server goes on).

use super::artefacts::{Measured, measure};
use super::catalogue::{UPLOAD_LIMIT, has_spheres};
use super::frame::{Rendered, all_models, prepared_of, render_model, scene_of};
use super::params::{Artefact, Fix, Model, NormalsOverlay, View};
use super::{ApiError, Shared, assets, export, overlay, pixel, png, polar};
use crate::picture::{Canvas, Panel, labelled_row};
use crate::render::{Prepared, primitive};
use crate::scene::Shape;
use axum::Router;
use axum::body::Body;
use axum::extract::rejection::QueryRejection;
use axum::extract::{Path, Query, Request, State};
use axum::http::{HeaderValue, StatusCode, header};
use axum::response::Response;
use axum::routing::{get, post};
use serde_json::{Value, json};
use std::sync::Arc;
use std::time::Instant;

type Pairs = Result<Query<Vec<(String, String)>>, QueryRejection>;

pub fn router(shared: Arc<Shared>) -> Router {
    Router::new()
        .route("/", get(|| async { asset_response("index.html") }))
        .route("/api/render", get(render))
        .route("/api/pixel", get(pixel_handler))
        .route("/api/scene", get(scene))
        .route("/api/exercise", get(exercise))
        .route("/api/polar", get(polar_handler))
        .route("/api/analysis", get(analysis))
        .route("/api/objects", get(objects))
        .route("/api/defaults", get(defaults))
        .route("/api/upload", post(upload))
        .route(
            "/{name}",
            get(|Path(name): Path<String>| async move { asset_response(&name) }),
        )
        .fallback(|| async { error_response(&not_found()) })
        .with_state(shared)
}

fn not_found() -> ApiError {
    ApiError {
        status: 404,
        parameter: None,
        message: "no such page: the server has the page (/), its assets and the API under /api/ (see docs/serve.md)"
            .into(),
    }
}

fn error_response(e: &ApiError) -> Response {
    let status = StatusCode::from_u16(e.status).unwrap_or(StatusCode::INTERNAL_SERVER_ERROR);
    respond(status, "application/json", e.json().into_bytes())
}

fn respond(status: StatusCode, content_type: &'static str, body: Vec<u8>) -> Response {
    let mut response = Response::new(Body::from(body));
    *response.status_mut() = status;
    let headers = response.headers_mut();
    headers.insert(header::CONTENT_TYPE, HeaderValue::from_static(content_type));
    headers.insert(header::CACHE_CONTROL, HeaderValue::from_static("no-store"));
    headers.insert("x-content-type-options", HeaderValue::from_static("nosniff"));
    response
}

fn ok(content_type: &'static str, body: Vec<u8>) -> Response {
    respond(StatusCode::OK, content_type, body)
}

fn json_response(value: &Value) -> Response {
    ok("application/json", value.to_string().into_bytes())
}

fn asset_response(name: &str) -> Response {
    match assets::asset(name) {
        Some((content_type, bytes)) => ok(content_type, bytes.to_vec()),
        None => error_response(&not_found()),
    }
}

/// Runs `work` on the blocking pool; a panic becomes HTTP 500.
async fn blocking(
    shared: Arc<Shared>,
    work: impl FnOnce(&Shared) -> Result<Response, ApiError> + Send + 'static,
) -> Response {
    match tokio::task::spawn_blocking(move || work(&shared)).await {
        Ok(Ok(response)) => response,
        Ok(Err(e)) => error_response(&e),
        Err(e) => error_response(&ApiError::internal(if e.is_panic() {
            "the request failed inside the server (a bug: please report it); the server goes on"
        } else {
            "the request was cancelled"
        })),
    }
}

fn view_of(pairs: Pairs) -> Result<View, ApiError> {
    let Query(pairs) =
        pairs.map_err(|e| ApiError::bad_request("query", format!("query: {}", e.body_text())))?;
    View::parse(&pairs)
}

/// JSON in a header: ASCII only (other characters escaped as `\uXXXX`).
fn header_json(value: &Value) -> Option<HeaderValue> {
    let mut out = String::new();
    for c in value.to_string().chars() {
        if c.is_ascii() && !c.is_ascii_control() {
            out.push(c);
        } else {
            let mut units = [0u16; 2];
            for unit in c.encode_utf16(&mut units) {
                out.push_str(&format!("\\u{unit:04x}"));
            }
        }
    }
    HeaderValue::from_str(&out).ok()
}

/// The view's picture of one model with its overlays, and the artefact's measurement.
fn picture(
    shared: &Shared,
    view: &View,
    prepared: &Prepared,
    rendered: &Rendered,
) -> Result<(Canvas, Option<Measured>), ApiError> {
    let mut canvas = rendered.framebuffer.to_canvas();
    if !matches!(rendered.model, Model::Shaded(_)) {
        // The reference has no polygons to draw over; its artefacts are zero.
        return Ok((canvas, None));
    }
    let unfixed = match (view.overlay, view.fix) {
        (Artefact::TJunctions, fix) if fix != Fix::None => {
            let plain = View {
                fix: Fix::None,
                ..view.clone()
            };
            Some(prepared_of(&shared.catalogue, &shared.cache, &plain)?.1)
        }
        _ => None,
    };
    let measured = measure(
        view.overlay,
        prepared,
        unfixed.as_ref().unwrap_or(prepared),
        &view.options,
        rendered,
    )?;
    if let Some(m) = &measured {
        overlay::marks(&mut canvas, prepared, &rendered.framebuffer, &m.marks);
    }
    if view.wireframe {
        overlay::wireframe(&mut canvas, prepared, &rendered.framebuffer);
    }
    if view.normals != NormalsOverlay::None {
        overlay::normals(&mut canvas, prepared, &rendered.framebuffer, view.normals);
    }
    Ok((canvas, measured))
}

fn render_png(shared: &Shared, view: &View) -> Result<Response, ApiError> {
    let start = Instant::now();
    let (_, prepared) = prepared_of(&shared.catalogue, &shared.cache, view)?;
    let models = match view.model {
        Model::All => all_models(&prepared),
        m => vec![m],
    };
    let mut panels = Vec::new();
    let mut stats = Vec::new();
    let mut summary = None;
    for model in models {
        let rendered = render_model(&shared.cache, &prepared, &view.options, model)?;
        let (canvas, measured) = picture(shared, view, &prepared, &rendered)?;
        shared.cache.give_back(rendered.framebuffer);
        summary = summary.or(measured.map(|m| m.summary));
        stats.push(json!({
            "model": model.name(),
            "evaluations": rendered.counts.evaluations,
            "per": rendered.evaluated_per,
            "polygons": rendered.counts.polygons,
            "pixels": rendered.counts.pixels,
            "ms": rendered.milliseconds,
        }));
        panels.push(Panel {
            canvas,
            title: model.name().to_uppercase(),
            caption: format!(
                "{} EVALUATIONS (1 PER {}), {:.1} MS",
                rendered.counts.evaluations,
                rendered.evaluated_per.to_uppercase(),
                rendered.milliseconds
            ),
        });
    }
    let canvas = match view.model {
        Model::All => labelled_row(&panels),
        _ => panels
            .pop()
            .map(|p| p.canvas)
            .ok_or_else(|| ApiError::internal("no picture"))?,
    };
    let bytes = png::encode(&canvas);
    let mut response = ok("image/png", bytes);
    let headers = response.headers_mut();
    if let [one] = stats.as_slice() {
        for (name, key) in [
            ("x-shadelab-evaluations", "evaluations"),
            ("x-shadelab-evaluated-per", "per"),
            ("x-shadelab-polygons", "polygons"),
            ("x-shadelab-pixels", "pixels"),
            ("x-shadelab-render-ms", "ms"),
        ] {
            let text = match &one[key] {
                Value::String(s) => s.clone(),
                v => v.to_string(),
            };
            if let Ok(v) = HeaderValue::from_str(&text) {
                headers.insert(name, v);
            }
        }
    }
    if let Some(v) = header_json(&Value::from(stats)) {
        headers.insert("x-shadelab-frames", v);
    }
    if let Some(v) = summary.as_ref().and_then(header_json) {
        headers.insert("x-shadelab-analysis", v);
    }
    if let Ok(v) = HeaderValue::from_str(&format!("{:.3}", start.elapsed().as_secs_f64() * 1e3)) {
        headers.insert("x-shadelab-total-ms", v);
    }
    Ok(response)
}

async fn render(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| render_png(shared, &view_of(pairs)?)).await
}

async fn analysis(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let Model::Shaded(_) = view.model else {
            return Err(ApiError::bad_request(
                "model",
                "model: artefacts are measured on flat, gouraud or phong",
            ));
        };
        let (_, prepared) = prepared_of(&shared.catalogue, &shared.cache, &view)?;
        let rendered = render_model(&shared.cache, &prepared, &view.options, view.model)?;
        let (_, measured) = picture(shared, &view, &prepared, &rendered)?;
        Ok(json_response(
            &measured.map_or(json!({ "overlay": "none" }), |m| m.summary),
        ))
    })
    .await
}

async fn pixel_handler(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let (_, prepared) = prepared_of(&shared.catalogue, &shared.cache, &view)?;
        let rendered = match view.model {
            Model::Shaded(_) => Some(render_model(&shared.cache, &prepared, &view.options, view.model)?),
            _ => None,
        };
        Ok(json_response(&pixel::pixel(
            &view,
            &prepared,
            &view.options,
            rendered.as_ref(),
        )?))
    })
    .await
}

async fn scene(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let (scene, _) = scene_of(&shared.catalogue, &view)?;
        Ok(ok(
            "text/plain; charset=utf-8",
            export::scene_toml(&view, &scene).into_bytes(),
        ))
    })
    .await
}

async fn exercise(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let (x, y) = view
            .pixel
            .ok_or_else(|| ApiError::bad_request("x", "x: give the pixel (x and y) the exercise is about"))?;
        let (_, prepared) = prepared_of(&shared.catalogue, &shared.cache, &view)?;
        let point = match view.model {
            Model::Shaded(_) => {
                let rendered = render_model(&shared.cache, &prepared, &view.options, view.model)?;
                pixel::exported_point(&prepared, &view.options, &rendered, x, y)?
            }
            Model::Reference => crate::render::probe::reference_terms(&prepared, x, y)
                .map_err(|e| ApiError::bad_request("model", e.to_string()))?
                .map(|(point, object, _)| (object, point.position, point.normal)),
            Model::All => {
                return Err(ApiError::bad_request(
                    "model",
                    "model: choose one model for an exercise",
                ));
            }
        };
        let (object, position, normal) = point
            .ok_or_else(|| ApiError::bad_request("x", format!("x: no surface covers pixel ({x}, {y})")))?;
        let text = export::exercise_toml(&view, &prepared, object, position, normal)?;
        Ok(ok("text/plain; charset=utf-8", text.into_bytes()))
    })
    .await
}

async fn polar_handler(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let (scene, _) = scene_of(&shared.catalogue, &view)?;
        let p = polar::polar(
            &scene.objects[0].material,
            scene.lighting.ambient,
            scene.lighting.specular_model,
            view.incidence,
        )?;
        Ok(json_response(&serde_json::to_value(p).unwrap_or(Value::Null)))
    })
    .await
}

async fn objects(State(shared): State<Arc<Shared>>) -> Response {
    blocking(shared, move |shared| {
        let entries: Vec<Value> = shared
            .catalogue
            .entries()
            .into_iter()
            .map(|entry| {
                let (reference, spheres) = shared
                    .catalogue
                    .scene(&entry.id)
                    .map(|(s, _)| (exact(&s), has_spheres(&s)))
                    .unwrap_or((false, false));
                let mut v = serde_json::to_value(&entry).unwrap_or(Value::Null);
                v["reference"] = reference.into();
                v["tessellation"] = spheres.into();
                v
            })
            .collect();
        Ok(json_response(
            &json!({ "objects": entries, "upload_limit": UPLOAD_LIMIT, "max_side": super::MAX_SIDE }),
        ))
    })
    .await
}

/// Whether every object is a primitive with an exact surface (the reference exists).
fn exact(scene: &crate::scene::Scene) -> bool {
    scene.objects.iter().all(|o| {
        !matches!(o.shape, Shape::Obj(_))
            && primitive(&o.shape)
                .ok()
                .flatten()
                .is_some_and(|p| !matches!(p.surface, crate::mesh::Surface::Faceted))
    })
}

async fn defaults(State(shared): State<Arc<Shared>>, pairs: Pairs) -> Response {
    blocking(shared, move |shared| {
        let view = view_of(pairs)?;
        let (scene, _) = shared.catalogue.scene(&view.object)?;
        Ok(json_response(&super::params::defaults(
            &view.object,
            &scene,
            exact(&scene),
        )))
    })
    .await
}

async fn upload(State(shared): State<Arc<Shared>>, request: Request) -> Response {
    let too_large = || ApiError {
        status: 413,
        parameter: Some("body".into()),
        message: format!(
            "body: the OBJ file is larger than the limit of {} MiB",
            UPLOAD_LIMIT >> 20
        ),
    };
    let declared = request
        .headers()
        .get(header::CONTENT_LENGTH)
        .and_then(|v| v.to_str().ok())
        .and_then(|v| v.parse::<u64>().ok());
    if declared.is_some_and(|n| n > UPLOAD_LIMIT as u64) {
        return error_response(&too_large());
    }
    let name = request
        .uri()
        .query()
        .and_then(|q| {
            q.split('&')
                .filter_map(|kv| kv.split_once('='))
                .find(|(k, _)| *k == "name")
                .map(|(_, v)| v.to_string())
        })
        .unwrap_or_else(|| "upload.obj".into());
    let bytes = match axum::body::to_bytes(request.into_body(), UPLOAD_LIMIT).await {
        Ok(bytes) => bytes,
        Err(_) => return error_response(&too_large()),
    };
    blocking(shared, move |shared| {
        let uploaded = shared.catalogue.upload(&name, &bytes)?;
        Ok(json_response(
            &serde_json::to_value(uploaded).unwrap_or(Value::Null),
        ))
    })
    .await
}
