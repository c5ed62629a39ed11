#!/usr/bin/env python3
"""Plants bugs in a scratch copy of phongd, one at a time, and says which tests catch each.

Each mutation names a file, an exact piece of its text (found exactly once)
and what replaces it. The tree is copied (the files git tracks or would
track, plus .deps/) into a scratch folder under /tmp with its own build
folder, never touched in place. The copy is built and tested once unmutated
(everything must pass), then for each mutation: plant it, rebuild, run the
tests, restore the file. A mutation is caught when some test fails (or the
build fails: then it is reported as such).

The tests are the suite ctest runs, stage by stage, cheapest first: each
GoogleTest binary in full (the same tests ctest runs in its shards; the GL tests
once per backend), then the HTTP suites, the backend agreement and the
include check through ctest. The libFuzzer runs
(SceneParserLibFuzzer, MeshFileLibFuzzer) are left out. A mutation stops at the first stage that
catches it, unless --full. Each stage has a timeout (--timeout, seconds): a
hang counts as caught by that stage.

    scripts/mutate.py                 # every mutation
    scripts/mutate.py --list          # their names
    scripts/mutate.py rotation_order_reversed queue_never_full   # these two, in this order
    scripts/mutate.py --full --keep   # every stage for every mutation; keep the scratch copy
    scripts/mutate.py --define PHONGD_TEST_CONTAINERS=OFF spot_exponent_floored  # without the container test
    scripts/mutate.py --stages unit,ctest --ctest-regex HttpContractGLTest digest_ignores_packed_numbers
    scripts/mutate.py --gtest-filter '*ClosedForm*' spot_exponent_floored  # only those cases

Builds use -j2 (PHONGD_MUTATE_JOBS to change it); mutations run one at a time.
"""
import argparse
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import xml.etree.ElementTree as ET

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# Taken out of the environment the stages inherit: phongd warns on stderr of
# every PHONGD_ variable it does not know, and the CLI tests compare stderr.
JOBS = os.environ.pop("PHONGD_MUTATE_JOBS", "2")


def m(name, path, original, replacement, why):
    return {"name": name, "file": path, "original": original, "replacement": replacement, "why": why}


MUTATIONS = [
    # --- The six of the first review ---
    m("cylinder_5pct_wider", "geometry/Tessellation.cpp",
      "glm::dvec3(cylinder.radius, cylinder.height, cylinder.radius)",
      "glm::dvec3(1.05 * cylinder.radius, cylinder.height, 1.05 * cylinder.radius)",
      "placement of the GL path's cylinder"),
    m("gl_falloff_0.3pct_low", "shaders/lighting.glsl",
      "return denominator > 1.0 ? 1.0 / denominator : 1.0;",
      "return denominator > 1.0 ? 0.997 / denominator : 1.0;",
      "f_rad 0.3 % low in the shader"),
    m("flat_lit_at_vertex", "shaders/surface.vert",
      "vec3 P = (u_worldFromObject * vec4(a_faceCenter, 1.0)).xyz;",
      "vec3 P = worldPosition.xyz;",
      "flat shading lit at each vertex, not the centroid"),
    m("rotation_order_reversed", "api/SceneParser.cpp",
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.z), glm::dvec3(0, 0, 1));\n"
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.y), glm::dvec3(0, 1, 0));\n"
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.x), glm::dvec3(1, 0, 0));\n",
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.x), glm::dvec3(1, 0, 0));\n"
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.y), glm::dvec3(0, 1, 0));\n"
      "    worldFromObject = glm::rotate(worldFromObject, glm::radians(rotate.z), glm::dvec3(0, 0, 1));\n",
      "Rx·Ry·Rz instead of Rz·Ry·Rx"),
    m("gouraud_not_interpolated", "gl/SurfaceProgram.cpp",
      "SHADED_QUALIFIER smooth", "SHADED_QUALIFIER flat",
      "Gouraud's colours not interpolated"),
    m("queue_never_full", "http/RenderQueue.cpp",
      "if (m_stopping || m_started == 0 || jobs.size() >= static_cast<std::size_t>(m_config.queueCapacity)) {",
      "if (m_stopping || m_started == 0) {",
      "submit() never refuses, so never 503"),
    # --- Shading terms ---
    m("ambient_ignores_Ia", "shaders/lighting.glsl",
      "vec3 I = u_ka * u_ambient * SURFACE_COLOR;", "vec3 I = u_ka * SURFACE_COLOR;", "ambient without Ia"),
    m("diffuse_ignores_Od", "shaders/lighting.glsl",
      "result = u_kd * SURFACE_COLOR * NdotL;", "result = u_kd * NdotL * vec3(1.0);", "diffuse without the colour"),
    m("specular_exponent_plus_one", "shaders/lighting.glsl",
      "float S = specularPower(max(dot(R, V), 0.0), u_shininess);",
      "float S = specularPower(max(dot(R, V), 0.0), u_shininess + 1.0);", "Phong's n off by one"),
    m("blinn_half_vector_unnormalised", "shaders/lighting.glsl",
      "vec3 H = safeNormalize(L + V, vec3(0.0));", "vec3 H = 0.5 * (L + V);", "H = (L + V)/2"),
    m("rv_not_clamped", "shaders/lighting.glsl",
      "float S = specularPower(max(dot(R, V), 0.0), u_shininess);",
      "float S = specularPower(abs(dot(R, V)), u_shininess);", "|R·V| instead of max(R·V, 0)"),
    m("reference_diffuse_drops_kd", "reference/Illumination.cpp",
      "return m.kd * m.color * NdotL + m.ks", "return m.color * NdotL + m.ks",
      "the reference's diffuse without kd"),
    # --- Attenuation and spots ---
    m("attenuation_linear_term_squared", "shaders/lighting.glsl",
      "float denominator = a.x + a.y * d + a.z * d * d;", "float denominator = a.x + a.y * d * d + a.z * d * d;",
      "a1·d² instead of a1·d"),
    m("reference_attenuation_constant_dropped", "reference/Illumination.cpp",
      "const double denominator = a.constant + a.linear * d + a.quadratic * d * d;",
      "const double denominator = a.linear * d + a.quadratic * d * d;", "the reference forgets a0"),
    m("spot_cutoff_2pct_wide", "gl/GLRenderer.cpp",
      "float(std::cos(glm::radians(spot.cutoff)))", "float(std::cos(glm::radians(1.02 * spot.cutoff)))",
      "the cone 2 % wider"),
    m("spot_exponent_ignored", "shaders/lighting.glsl",
      "float fAng = specularPower(cosAlpha, u_lightParameters[i].y);", "float fAng = cosAlpha;", "e = 1 always"),
    # --- Area lights ---
    m("area_samples_not_centred", "geometry/AreaLightSampling.cpp",
      "const double offset = 0.5 / strata;", "const double offset = 0.0;", "t on the strata's edges"),
    m("area_emitter_normal_flipped", "geometry/AreaLightSampling.cpp",
      "glm::normalize(glm::cross(light.u, light.v))", "glm::normalize(glm::cross(light.v, light.u))",
      "a rectangle emits toward v × u"),
    m("area_emitter_cosine_dropped", "shaders/lighting.glsl",
      "float emitterCosine = max(dot(emitterNormal, -L), 0.0);", "float emitterCosine = 1.0;",
      "no emitter cosine on the GL path"),
    m("reference_area_cosine_dropped", "reference/Illumination.cpp",
      "radialAttenuation(light.attenuation, d) * std::max(glm::dot(normal, -L), 0.0) *",
      "radialAttenuation(light.attenuation, d) *",
      "no emitter cosine in the reference's area-light highlight"),
    # --- Transforms ---
    m("translate_negated", "api/SceneParser.cpp",
      "worldFromObject = glm::translate(worldFromObject, translate);",
      "worldFromObject = glm::translate(worldFromObject, -translate);", "T(−t)"),
    m("uniform_scale_ignored", "api/SceneParser.cpp",
      'scale = glm::dvec3(reader.number("scale", 1.0, Range::any()));',
      'scale = glm::dvec3(reader.number("scale", 1.0, Range::any()) * 0.0 + 1.0);', "\"scale\": 2 does nothing"),
    m("gl_normals_not_inverse_transpose", "gl/GLRenderer.cpp",
      "const glm::dmat3 inverseTranspose = glm::transpose(glm::inverse(linear));",
      "const glm::dmat3 inverseTranspose = linear;", "normals by M, not M⁻ᵀ"),
    m("reference_normals_not_inverse_transpose", "reference/RayGeometry.cpp",
      "glm::transpose(glm::inverse(glm::dmat3(object.worldFromObject)))", "glm::dmat3(object.worldFromObject)",
      "the reference's normals by M"),
    m("plane_edges_swapped", "geometry/Tessellation.cpp",
      "glm::dvec4(u * plane.size.x, 0.0), glm::dvec4(normal, 0.0),\n"
      "                                  glm::dvec4(v * plane.size.y, 0.0)",
      "glm::dvec4(u * plane.size.y, 0.0), glm::dvec4(normal, 0.0),\n"
      "                                  glm::dvec4(v * plane.size.x, 0.0)",
      "the plane's width along its height"),
    m("torus_tube_5pct_thick", "geometry/Tessellation.cpp",
      "return unitTorus(level, torus.minorRadius / torus.majorRadius);",
      "return unitTorus(level, 1.05 * torus.minorRadius / torus.majorRadius);", "the GL torus's tube"),
    # --- Encoding ---
    m("srgb_gamma_2_2", "image/ImageEncoder.cpp",
      "1.055 * std::pow(linear, 1.0 / 2.4) - 0.055", "std::pow(linear, 1.0 / 2.2)", "a plain 2.2 gamma"),
    m("srgb_linear_segment_slope", "image/ImageEncoder.cpp",
      "12.92 * linear :", "12.0 * linear :", "the linear segment's slope"),
    m("png16_truncates", "image/ImageEncoder.cpp",
      "return static_cast<std::uint16_t>(std::lround(65535.0 * v));",
      "return static_cast<std::uint16_t>(65535.0 * v);", "16-bit values truncated, not rounded"),
    m("exr_half_floats", "image/oiio/OiioPlugin.cpp",
      "            OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::FLOAT);",
      "            OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::HALF);", "EXR stored as half floats"),
    # --- Parser ranges ---
    m("shininess_may_be_negative", "api/SceneParser.cpp",
      'material.shininess = reader.number("shininess", material.shininess, Range::atLeast(0.0));',
      'material.shininess = reader.number("shininess", material.shininess, Range::any());', "n < 0 accepted"),
    m("sphere_radius_may_be_zero", "api/SceneParser.cpp",
      'sphere.radius = reader.number("radius", sphere.radius, positive);',
      'sphere.radius = reader.number("radius", sphere.radius, Range::atLeast(0.0));', "radius 0 accepted"),
    # --- HTTP limits ---
    m("declared_body_limit_off", "http/RequestChecks.cpp",
      "    return std::stoull(length) > limit;\n}", "    return std::stoull(length) > 2 * limit;\n}",
      "a declared body up to twice the limit read"),
    # --- One table per fact: names, routes, the connection seam ---
    m("format_names_swapped", "api/SceneNames.h",
      '{ImageFormat::Png16, "png16"}, {ImageFormat::Exr, "exr"}',
      '{ImageFormat::Png16, "exr"}, {ImageFormat::Exr, "png16"}', "\"exr\" read as png16"),
    m("object_shading_takes_drawn_names", "api/SceneParser.cpp",
      'reader.choice("shading", kObjectShadingNames, ShadingMethod::Auto)',
      'reader.choice("shading", kDrawnMethodNames, ShadingMethod::Auto)', "an object's \"auto\" refused"),
    m("route_answers_an_undocumented_method", "http/Routes.cpp",
      "route(\"/v1/meshes\", {{Method::Put, &H::uploadMesh}}),",
      "route(\"/v1/meshes\", {{Method::Put, &H::uploadMesh}, {Method::Post, &H::uploadMesh}}),",
      "POST /v1/meshes served, and in Allow, but not in api/openapi.json"),
    m("accepted_socket_off_the_accepting_thread", "http/ServerCore.cpp",
      "bool AcceptingThreadQueue::enqueue(std::function<void()> fn) {\n    fn();",
      "bool AcceptingThreadQueue::enqueue(std::function<void()> fn) {\n    std::thread(fn).detach();",
      "the accept hook run on a thread of its own"),
    # Planted in finish(), where a client's own key names the pointer: pointerOf()
    # is only ever given the parser's literal field names, none with a ~ or a /,
    # so dropping its escape changed nothing a test could see.
    m("pointer_tokens_unescaped", "api/FieldReader.cpp",
      'm_problems.add(m_pointer + "/" + escapePointerToken(item.key()), "unknown field");',
      'm_problems.add(m_pointer + "/" + item.key(), "unknown field");',
      "422 pointers without ~0 / ~1 escapes"),
    # --- Where the data was thin: each of these survived every test once ---
    m("digest_ignores_packed_numbers", "api/FastArrays.cpp",
      "piece.digest = sha256Of(cells, piece.count * sizeof(cells[0]));\n    });",
      "piece.digest = sha256Of(cells, 0);\n    });",
      "the ETag ignores what every array over 16 numbers holds"),
    m("gltf_normals_not_inverse_transpose", "api/GltfLoader.cpp",
      "glm::transpose(glm::inverse(glm::dmat3(instance.world)))", "glm::dmat3(instance.world)",
      "a glTF node's normals by M, not M⁻ᵀ"),
    m("gl_attenuation_clamp_dropped", "shaders/lighting.glsl",
      "return denominator > 1.0 ? 1.0 / denominator : 1.0;", "return 1.0 / denominator;",
      "f_rad = 1/denominator, above 1 near the light"),
    m("spot_exponent_floored", "shaders/lighting.glsl",
      "float fAng = specularPower(cosAlpha, u_lightParameters[i].y);",
      "float fAng = specularPower(cosAlpha, floor(u_lightParameters[i].y));", "e = 2.5 drawn as 2"),
    m("reference_spot_exponent_floored", "reference/Illumination.cpp",
      "return power(cosAlpha, spot.exponent)", "return power(cosAlpha, std::floor(spot.exponent))",
      "the reference's e = 2.5 as 2"),
    # --- Planner ---
    m("mesh_normal_turn_halved", "plan/MeshFacts.cpp",
      "facts.normalTurn = zeroNormal ? glm::pi<double>() : std::acos(smallestCos);",
      "facts.normalTurn = zeroNormal ? glm::pi<double>() : 0.5 * std::acos(smallestCos);",
      "a mesh's normals predicted to turn half as far"),
    m("planner_takes_the_dearest", "plan/Planner.cpp",
      "(meets && (!bestMeets || cost < bestCost))", "(meets && (!bestMeets || cost > bestCost))",
      "among the choices within budget, the costliest"),
    # --- One frame, one plan; the mesh terms; the metric at a cone's edge ---
    m("comparison_admits_on_default_limits", "compare/SceneComparison.cpp",
      "auto frame = std::make_shared<const PlannedFrame>(planFrame(scene, renderer.limits()));",
      "auto frame = std::make_shared<const PlannedFrame>(planFrame(scene, Limits{}));",
      "a comparison planned and admitted with the default limits, not the renderer's"),
    m("mesh_cell_terms_dropped", "plan/ErrorModel.cpp",
      "k(c.gouraudPlanar.diffuse) * h * h * r.curvatureWorld[0] +",
      "k(c.gouraudPlanar.diffuse) * 0.0 * h * h * r.curvatureWorld[0] +",
      "a mesh's Gouraud error blind to L, V and the falloff across its triangles"),
    m("mesh_cone_edge_dropped", "plan/ErrorModel.cpp",
      "terms.fixed = r.edgeJump + nearLightBound(view, h) + c.phongPlanar;",
      "terms.fixed = nearLightBound(view, h) + c.phongPlanar;",
      "a spot's cone edge across a mesh predicted 0 (the disc lost between a quad's vertices)"),
    m("planar_cell_bound_fitted", "plan/ErrorModel.cpp",
      "TermConstants gouraudPlanar{0.25, 0.25};", "TermConstants gouraudPlanar{0.09301, 0.07165};",
      "a plane's Gouraud cells bounded by the old fitted h², not R²/2 of the cell's enclosing circle"),
    m("planar_lobe_kink_dropped", "plan/ErrorModel.cpp",
      "k(c.flatPlanar.specular) * cell * lobeKinkWorld;", "0.0 * cell * lobeKinkWorld;",
      "a face's Gouraud cells blind to the kink of max(R·V, 0) at shininess 1"),
    m("area_specular_part_dropped", "plan/ErrorModel.cpp",
      "part(kCalibration.areaSpecular, at.specular) * at.lobeChange +\n",
      "0.0 * at.lobeChange +\n",
      "an area light's M points predicted to miss nothing of the highlight"),
    m("area_samples_exponent_doubled", "plan/ErrorModel.cpp",
      "AreaTerm areaDiffuse{0.3402, 0.62, 0.79};", "AreaTerm areaDiffuse{0.3402, 0.62, 1.58};",
      "an area light's diffuse sampling error predicted to fall as 1/M^1.58"),
    m("terminator_step_dropped", "plan/ErrorModel.cpp",
      "            terms.fixed += light.terminatorStep;\n", "",
      "a broad highlight lit from behind predicted not to step at the terminator"),
    m("crossing_step_dropped", "plan/ErrorModel.cpp",
      "crossingStep = std::max(crossingStep, crossing.contrast);", "crossingStep = std::max(crossingStep, 0.0);",
      "a curved surface cutting through another object predicted not to move the curve where they meet"),
    m("crossing_share_ignored", "plan/ErrorModel.cpp",
      "crossing.otherShares ? allowed / 2.0 : crossing.otherDepth", "crossing.otherShares ? 0.0 : crossing.otherDepth",
      "two crossing curved objects, both planned, each allowed the whole half pixel of stray"),
    m("crossing_resting_sphere_charged", "plan/SurfaceCrossings.cpp",
      "if (!capUnderAPixel(curved, placement, footprint, surface.faces[f])) faces.push_back(f);", "faces.push_back(f);",
      "a sphere resting on a floor, its cap under a quarter pixel, charged as a near-tangent crossing"),
    m("crossing_sine_unwidened", "plan/SurfaceCrossings.cpp",
      "leastSine(angle, turn + piece.spread)", "leastSine(angle, 0.0)",
      "a crossing's sin θ taken at each cell's centre only, not its least over the cell"),
    m("emitter_kink_dropped", "plan/ErrorModel.cpp",
      "if (std::abs(side) < bound.radius) at.emitterKink = at.diffuse;", "",
      "an area light's plane cutting a floor predicted smooth there"),
    # clamp_kink_dropped ("return 0.0;" for clampKinkSlope's slope) is left
    # out: no promise can see it. The GL path interpolates unclamped vertex
    # colours and clamps each fragment (shaders/surface.frag), and min(1, I) is
    # 1-Lipschitz, so the clamp adds nothing to what interpolation misses: on a
    # floor saturated under a point light (kd 0.8, Il 2, 2 above a 4 × 4 plane)
    # Gouraud measures 1.29, 0.32, 0.07/255 at levels 8, 16, 32, falling as h²,
    # while the plan, the term in it, predicts 88.8, 41.2, 19.8/255 (first order).
    m("near_light_bound_dropped", "plan/ErrorModel.cpp",
      "if (cell * std::max(light.lightRate, light.attenuationRate) > kNearLightCell)",
      "if (false && cell * std::max(light.lightRate, light.attenuationRate) > kNearLightCell)",
      "a light nearer than a cell trusted to the Taylor terms"),
    m("cone_edges_not_left_out", "reference/ReferenceRenderer.cpp",
      "if (!conesAtCentre.empty() && conesAtCentre[there] != conesAtCentre[here]) return true;",
      "if (false && !conesAtCentre.empty() && conesAtCentre[there] != conesAtCentre[here]) return true;",
      "compare's interior keeps the pixels on a spot cone's edge"),
    # --- s7-C ---
    m("body_read_past_its_piece", "http/ConnectionStream.cpp",
      "const ssize_t n = receive(ptr, size);", "const ssize_t n = receive(ptr, kReadAhead);",
      "a body's direct read takes the next request's bytes with it"),
    m("body_deadline_unchecked", "http/ConnectionStream.cpp",
      "if (m_readDeadline && Clock::now() >= *m_readDeadline) {",
      "if (false && m_readDeadline && Clock::now() >= *m_readDeadline) {",
      "a client that keeps sending is not cut at the deadline"),
    m("gltf_unplaced_negative_zero", "api/GltfLoader.cpp",
      "positions[3 * i + c] = p + 0.0f;", "positions[3 * i + c] = p;",
      "an unmoved glTF primitive keeps -0 where the placed one gives +0"),
    m("gltf_listed_last_bad_index", "api/GltfLoader.cpp",
      "if (index >= vertices && bad == corners) bad = i;", "if (index >= vertices) bad = i;",
      "a triangle list's problem names its last index past the vertices, not its first"),
    m("fast_arrays_quote_not_structural", "api/FastArrays.cpp",
      "_mm_cmpeq_epi8(chunk, _mm_set1_epi8('\"'))", "_mm_cmpeq_epi8(chunk, _mm_set1_epi8('{'))",
      "a ']' in a string of an array ends the array"),
    m("helpers_not_stopped_by_a_failure", "api/HelperThreads.cpp",
      "next = count;  // the others take no more", "// the others take no more",
      "a failed piece leaves the helpers doing all the rest"),
    m("packed_digest_in_the_next_slot", "api/SceneDigest.cpp",
      "digests[i] = *packed.digest;", "digests[(i + 1) % digests.size()] = *packed.digest;",
      "a long array's digest stored as its neighbour's"),
    # --- s7-A ---
    m("chord_grazing_dropped", "plan/ChordError.cpp",
      "return R > 1.0 ? std::sqrt(2.0 / R - 1.0 / (R * R)) : 1.0;", "return 1.0;",
      "the chord's bound taken where the view is head-on, never at the grazing rim"),
    m("chord_lobe_ignores_light_behind", "plan/ChordError.cpp",
      "const double psi = light.widestLightEye;", "const double psi = 0.0;",
      "the chord's bound finds no highlight at the rim, as if every light were at the eye"),
    m("chord_grazing_ray_at_depth", "plan/ChordError.cpp",
      "if (s * s < twice) return 2.0 * std::asin(s);", "if (s * s < twice) return std::sqrt(twice);",
      "a ray too grazing to reach the triangles' depth taken to cross them at their deepest point"),
    m("cylinder_grazing_as_sphere", "plan/ChordError.cpp",
      "return std::min(tube / std::max(sine * sine, 1e-12), 1e9);", "return R;",
      "a cylinder seen toward its axis taken as grazing as a sphere its size"),
    m("torus_outline_tube_only", "geometry/Tessellation.cpp",
      "level = std::max(level, std::ceil(kPi * std::sqrt(radiusPixels + outerPixels / 4.0)));", "(void)outerPixels;",
      "a torus's outline level counting the tube's chord alone"),
    m("terminator_step_at_centre", "plan/ErrorModel.cpp",
      "const double atTerminator = view.blinn ? std::sin(at.widestLightEye / 2.0) : behindMost;",
      "const double atTerminator = view.blinn ? std::sqrt((1.0 + at.behind) / 2.0) : std::min(behindMost, at.behind);",
      "the highlight's step at the terminator taken at the object's centre only"),
    # --- s8-L ---
    m("repeated_points_not_welded", "api/CreasedNormals.cpp",
      "if (place[v] != v) shared[v] = shared[place[v]] = 1;", "(void)place;",
      "a mesh's computed normals taken over each vertex's own faces, a seam's two sides apart"),
    m("weld_cells_sided_at_round_numbers", "api/CreasedNormals.cpp",
      "* perCell + 0.5); };", "* perCell); };",
      "the weld's cells have their sides at round numbers: a seam at 0 and sin 2π fall apart"),
    m("faces_of_no_area_claim_edges", "api/CreasedNormals.cpp",
      "if (direction[t] == glm::dvec3(0.0)) continue;", "(void)0;",
      "a face of no area meets the faces beside it at a hard edge"),
    m("attenuation_clamp_seen_as_flat", "plan/ErrorModel.cpp",
      "    if (denominator > 1.0) return d;\n    if (a.quadratic > 0.0) {",
      "    if (denominator > 1.0) return d;\n    return std::numeric_limits<double>::infinity();\n    if (a.quadratic > 0.0) {",
      "f_rad taken as flat over an object wherever it is clamped at 1 at the nearest point"),
    m("attenuation_kink_dropped", "plan/ErrorModel.cpp",
      "    if (released == d || !std::isfinite(released)) return 0.0;", "    (void)released;\n    return 0.0;",
      "f_rad's clamp releasing on a face seen as smooth, not as a kink"),
    # --- s8-A ---
    m("area_horizon_step_dropped", "plan/ErrorModel.cpp",
      "part(kCalibration.areaHorizon, at.specular) * at.horizonStep);", "0.0 * at.horizonStep);",
      "an area light crossing a point's horizon predicted to drop no highlight there"),
    m("area_diffuse_change_one_cosine", "plan/ErrorModel.cpp",
      "return std::min(1.0, height * (2.0 * turn + falloff));", "return std::min(1.0, height * (turn + falloff));",
      "an area light's diffuse integrand taken to change by one cosine's turn, not N·L's and the emitter's"),
    # area_nearest_from_centre (the light's nearest point taken at its centre)
    # is left out: on the random and swept scenes the changes it shrinks stay at
    # their cap of 1, so no test sees it; it would only loosen nothing.
    # --- s8-B ---
    # chord_last_light_only and chord_bound_not_carried_up: see s9-B below.
    m("terminator_not_a_light_edge", "reference/ReferenceRenderer.cpp",
      "return !litAtCentre.empty() && ((litAtCentre", "return false && ((litAtCentre",
      "the pixels beside the terminator under a highlight measured as interior, not left out as a light's edge"),
    m("terminator_edge_without_highlight", "reference/ReferenceRenderer.cpp",
      "(horizonStepAtCentre[there] | horizonStepAtCentre[here])) != 0", "~std::uint64_t(0)) != 0",
      "every terminator left out, a highlight stepping there or not"),
    m("terminator_move_without_depth", "plan/ChordError.cpp",
      "return (depth + turn * across) * view.pixelsPerUnit;", "return turn * across * view.pixelsPerUnit;",
      "the chord's move of the terminator counting L's turn and the torus's sagitta, not the triangles' depth"),
    m("terminator_step_never_charged_per_fragment", "plan/ErrorModel.cpp",
      "if (method != ShadingMethod::Phong || terminatorShiftPixels(view, object, level, light) > terminatorEdgePixels(view)) {",
      "if (method != ShadingMethod::Phong) {",
      "the terminator's step left out per fragment however far the chord moves the terminator"),
    m("silhouette_beyond_frame_ignored", "reference/ReferenceRenderer.cpp",
      "    if (objectBeyondFrame.empty()) return mask;", "    if (true || objectBeyondFrame.empty()) return mask;",
      "a silhouette just outside the frame not left out of the border pixels beside it"),
    # --- s9-A ---
    m("highlight_peak_blinn_full_angle", "plan/HighlightPeak.cpp",
      "const double cosine = blinn ? std::cos(delta / 2.0) : std::cos(delta);", "const double cosine = std::cos(delta);",
      "a flat face's Blinn highlight bounded by cos δ, as Phong's, not cos(δ/2)"),
    m("highlight_peak_arcs_never_cross", "plan/HighlightPeak.cpp",
      "if (arcsCross(a1, a2, b1, b2)) return 0.0;", "if (false) return 0.0;",
      "a face and a light whose outlines cross, seen from the mirrored eye, taken as apart"),
    m("highlight_peak_face_inside_light_missed", "plan/HighlightPeak.cpp",
      "        if (b.size() > 1 && insideSpherical(p, b)) return 0.0;", "        if (false) return 0.0;",
      "a face wholly inside the light's outline, seen from the mirrored eye, taken as apart"),
    m("cylinder_side_blinn_sum_not_halved", "plan/HighlightPeak.cpp",
      "const double m = least([](double c) { return c; }) / 2.0;", "const double m = least([](double c) { return c; });",
      "a cylinder side's |H·a| taken as |L·a + V·a|, not half of it"),
    m("flat_mesh_computed_normals_unchecked", "plan/FlatFaces.cpp",
      "if (glm::dot(planeNormals[t], planeNormals[0]) < kAlong) return {};", "if (false) return {};",
      "a small mesh with computed (averaged, turning) normals taken as flat faces"),
    m("highlight_peak_eye_not_mirrored", "plan/HighlightPeak.cpp",
      "the face's plane\n    const glm::dvec3 mirroredEye = view.eye - 2.0 * eyeHeight * n;",
      "the face's plane\n    const glm::dvec3 mirroredEye = view.eye;",
      "a flat face's highlight bounded from the angle seen from the eye, not from its mirror image"),
    m("highlight_peak_charged_nowhere", "plan/ErrorModel.cpp",
      "at.highlightPeak = highlightPeak(scene, light, object);", "at.highlightPeak = 0.0;",
      "an area light's highlight taken to reach no object"),
    # --- s9-L ---
    m("pieces_of_indices_kept_as_indices", "api/FastArrays.cpp",
      "if (piece.asIndices && !packed.asIndices) {", "if (false) {",
      "a piece of integers in an array of floats keeps its cells as integers"),
    m("piece_non_indices_counted_from_the_piece", "api/FastArrays.cpp",
      "packed.nonIndices.push_back(piece.first + at);", "packed.nonIndices.push_back(at);",
      "the first non-indices of a later piece named from that piece's start, not the array's"),
    m("piece_cut_inside_a_number", "api/FastArrays.cpp",
      "cut(at + std::size_t(__builtin_ctz(mask)));",
      "cut(at + std::size_t(__builtin_ctz(mask)) - 1);",
      "a piece cut one byte before its comma, inside the last number"),
    m("multipart_header_not_checked", "http/MultipartBody.cpp",
      "    if (!isHeaderLine(line)) return false;", "    if (false) return false;",
      "a part's header line taken without the checks httplib makes"),
    m("multipart_boundary_followed_by_anything", "http/MultipartBody.cpp",
      "if (after != kLineEnd) return", "if (false) return",
      "a boundary followed by anything but a line's end or -- read on as the next part"),
    m("multipart_header_names_case_sensitive", "http/MultipartBody.cpp",
      "if (std::tolower(static_cast<unsigned char>(s[i])) != std::tolower(static_cast<unsigned char>(prefix[i]))) {",
      "if (s[i] != prefix[i]) {",
      "a part's content-type: (lower case) not read as its Content-Type"),
    # --- s9-B ---
    # chord_bound_not_carried_up (a light left out of the elevations above
    # its growth) is left out: run, not caught. No test can see it: each
    # light's part is the same with or without it up to its last elevation,
    # so an added light still only adds (LightAddedTest), and the largest
    # sum over elevations it drops is within 2 % of the whole (2.28 against
    # 2.33/255 on the two-light case of the sphere's exact-ray test).
    # cylinder_tube_seen_halved (a circular cylinder's cross-section taken
    # as a tube of half its pixels) is left out: run, not caught, since
    # the exact rays at a cylinder come to 0.28 of the bound at the most and
    # halving the tube lowers it by about 1/√2.
    m("chord_last_light_only", "plan/ChordError.cpp",
      "atStep[j].diffuse += diffuse;", "atStep[j].diffuse = diffuse;",
      "the chord's diffuse part at an elevation the last light's alone, not every light's summed"),
    m("chord_circle_turn_shrunk", "plan/ChordError.cpp",
      "return std::atan2(u * c, 1.0 - u * s);", "return std::atan2(u * c * c, 1.0 - u * s);",
      "the exact normal turn on a circle shrunk once more by the cosine of the ray's elevation"),
    # --- s9-C ---
    m("cost_phong_lights_once_a_fragment", "plan/CostEstimate.cpp",
      "work.fragmentLightEvaluations = pixels * evaluations;", "work.fragmentLightEvaluations = pixels;",
      "the GL estimate counts one light evaluation a Phong fragment, whatever the lights and area points"),
    m("cost_edge_quads_left_out", "plan/CostEstimate.cpp",
      "work.triangleLightEvaluations = std::min(double(triangles) / 2.0, pixels) * evaluations;",
      "work.triangleLightEvaluations = 0.0;",
      "the GL estimate leaves out the fragments a Phong triangle's edges add"),
    m("cost_triangles_free", "plan/CostEstimate.cpp",
      "kTriangleNs * work.triangles + kVertexNs * work.vertices + kVertexLightNs * work.vertexLightEvaluations;\n}",
      "kVertexNs * work.vertices + kVertexLightNs * work.vertexLightEvaluations;\n}",
      "the GL estimate of a frame leaves its triangles' set-up out"),
    m("area_budget_not_returned", "plan/Planner.cpp",
      "    returnUnusedBudgetToAreaLights(scene, analysis, plan);\n", "",
      "auto area lights keep the points half the budget gave them, whatever the objects leave"),
    # --- s10-L ---
    m("depth_placeholders_not_counted", "api/CompactJson.cpp",
      "firstTooDeep(input, maxDepth, prepacked.has_value())", "firstTooDeep(input, maxDepth, false)",
      "a long array read ahead no longer counts as a level of nesting"),
    m("converted_piece_not_rehashed", "api/FastArrays.cpp",
      "if (packable(piece)) piece.digest = sha256Of(cells, piece.count * sizeof(cells[0]));  // its cells changed",
      "// not hashed again",
      "a piece of integers in an array of floats keeps the digest of its integer cells"),
    m("piece_cut_one_comma_late", "api/FastArrays.cpp",
      "skip > 1; --skip)", "skip > 0; --skip)",
      "a piece cut at the comma after its block's last, one element past the digest's block"),
    # --- s11-L ---
    m("filling_minus_zero_not_an_index", "api/JsonNumber.h",
      "number.isIndex = !negative || integerPart == 0;", "number.isIndex = !negative;",
      "a compact \"-0\" read as a float, where nlohmann reads it as the integer 0"),
    m("filling_eight_fraction_digits_scaled_by_seven", "api/JsonNumber.h",
      "return double(digits) / kPowersOfTen[fractionRun];",
      "return double(digits) / kPowersOfTen[fractionRun < 8 ? fractionRun : 7];",
      "a compact number of 8 fraction digits scaled by 10^-7"),
    m("filling_separator_not_its_end", "api/JsonNumber.h",
      "if (fractionRun != 0 && p + fractionRun == end) {",
      "if (fractionRun != 0) {",
      "a compact number's fraction taken to end at its separator without looking (\"1.5e3,\" read as 1.5)"),
    m("filling_long_fraction_digits_unbounded", "api/JsonNumber.h",
      "integerDigits + 8 + moreRun > 15) return false;", "integerDigits + 8 + moreRun > 16) return false;",
      "a compact number of 16 digits read by one division, past 2^53 where it may round twice"),
    m("filling_long_fraction_scaled_short", "api/JsonNumber.h",
      "magnitude = double(digits) / kPowersOfTen[8 + moreRun];", "magnitude = double(digits) / kPowersOfTen[7 + moreRun];",
      "a compact number of 9 to 15 fraction digits scaled by one power of ten too few"),
    m("nul_in_strings_not_looked_for", "api/FastArrays.cpp",
      'if (text.substr(i + 1, end - (i + 1)).find("\\\\u0000") != std::string_view::npos) return std::nullopt;',
      "",
      "a string spelled as a placeholder (\\u0000 and an index) taken for a packed array"),
    # --- s10-G ---
    m("planar_lobe_curvature_at_least_deflection_only", "plan/PlanarLobe.cpp",
      "    if (from >= falling) return curvatureAt(n, from);",
      "    if (true || from >= falling) return curvatureAt(n, from);",
      "the planar lobe's curvature taken at the least deflection alone, not its largest over the flanks beyond"),
    m("planar_lobe_shininess_one_curvature_dropped", "plan/PlanarLobe.cpp",
      "lobe.curvature = from <= kFalls ? kLargestK : std::cos(from) + std::sin(from);",
      "lobe.curvature = from <= kFalls ? 0.0 : 0.0;",
      "at shininess 1 (f'' = 0) the curvature R·V's own turn gives it left out"),
    m("directional_deflection_along_travel", "plan/HighlightPeak.cpp",
      "return leastDeflectionFromDirection(face, -glm::normalize(d.direction), view, twoSided);",
      "return leastDeflectionFromDirection(face, glm::normalize(d.direction), view, twoSided);",
      "a directional light's least deflection taken from the way it travels, not L"),
    m("point_light_held_by_itself", "plan/HighlightPeak.cpp",
      "if (b.size() > 1 && insideSpherical(p, b)) return 0.0;",
      "if (insideSpherical(p, b)) return 0.0;",
      "a point light's single direction taken to hold every face corner: its least deflection always 0"),
    m("face_lobe_height_for_curvature", "plan/ErrorModel.cpp",
      "(onFace ? onFace->curvature : n) * highlightRate * highlightRate * light.specular;",
      "(onFace ? onFace->height * n : n) * highlightRate * highlightRate * light.specular;",
      "the planar Gouraud term scales the peak's curvature by the lobe's height, not its curvature over the flanks"),
    # --- s10-P ---
    m("chord_cell_light_fixed", "plan/ChordCells.cpp",
      "return LightSeen{to / distance, std::min(kPi, turnWithin(cell.radius, distance) + own)};",
      "return LightSeen{to / distance, std::min(kPi, own)};",
      "the chord's cells take L at a cell's centre for all its points: a near light's turn across the cell is dropped"),
    m("chord_cell_lit_unwidened", "plan/ChordCells.cpp",
      "const ChordBandLight& seen = cells.at(b, j, wideningClass(moved));",
      "const ChordBandLight& seen = cells.at(b, j, 0);",
      "the chord's bands count only the cells lit before the chord moves N and L, not those it may light"),
    # --- The JSON number reader (JsonNumber.h) ---
    m("json_number_exact_path_too_wide", "api/JsonNumber.h",
      "if (!integer && digits <= kExactSignificand && scale >= -22 && scale <= 22) {",
      "if (!integer && digits <= 2 * kExactSignificand && scale >= -22 && scale <= 22) {",
      "a number whose digits pass 2^53 is read by the one-operation path, rounded twice"),
]

# Cheapest first; a mutation stops at the first that catches it (unless --full).
# phongd_gl_tests runs as two processes, one per backend, as ctest's shards
# deal it out (so that a stage's failure names its backend); the backend
# agreement runs in the ctest stage, one process per scene.
GL_TESTS = "build/tests/phongd_gl_tests"
STAGES = [
    ("core", ["build/tests/phongd_core_tests"]),
    ("plan", ["build/tests/phongd_plan_tests"]),
    ("reference", ["build/tests/phongd_reference_tests"]),
    ("unit", ["build/tests/phongd_unit_tests"]),
    ("gl-egl", [GL_TESTS, "--gtest_filter=-*osmesa*:Scenes/BackendAgreementGLTest.*"]),
    ("gl-osmesa", [GL_TESTS, "--gtest_filter=*osmesa*"]),
    ("ctest", ["ctest", "--test-dir", "build", "-j" + JOBS, "-R", "GLTest$|BackendAgreementGLTest|ReferenceShares",
               "-E", "LibFuzzer"]),
    ("cli", ["build/tests/phongd_cli_tests"]),
]
TARGETS = ["phongd", "phongd_oiio", "phongd_core_tests", "phongd_plan_tests", "phongd_reference_tests", "phongd_unit_tests", "phongd_gl_tests", "phongd_http_tests", "phongd_cli_tests"]


def run(command, cwd, timeout, log):
    # In a process group of its own, killed whole on a timeout: killing the
    # command alone would leave its children (make's compilers, ctest's tests)
    # running on into the next build in the same folder.
    with open(log, "w") as out:
        process = subprocess.Popen(command, cwd=cwd, stdout=out, stderr=subprocess.STDOUT, start_new_session=True)
        try:
            return process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            return "timeout"


def copy_tree(scratch):
    files = subprocess.run(["git", "ls-files", "-co", "--exclude-standard", "-z"], cwd=REPO, check=True,
                           capture_output=True).stdout.decode().split("\0")
    for name in filter(None, files):
        source = os.path.join(REPO, name)
        if not os.path.isfile(source):
            continue  # deleted in the working tree
        target = os.path.join(scratch, name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(source, target)
    if os.path.isdir(os.path.join(REPO, ".deps")):
        shutil.copytree(os.path.join(REPO, ".deps"), os.path.join(scratch, ".deps"))
    # The npm packages that scripts/setup.sh installed: the build bundles the
    # playground from web/node_modules, and the node tests run from them.
    for folder in ("web/node_modules", "tests/contract/node_modules"):
        if os.path.isdir(os.path.join(REPO, folder)):
            os.symlink(os.path.join(REPO, folder), os.path.join(scratch, folder))


def failed_tests(stage, command, scratch, log):
    """The names of the tests that failed in a stage, from GoogleTest's XML or ctest's log."""
    names = []
    if command[0] == "ctest":
        failed = os.path.join(scratch, "build/Testing/Temporary/LastTestsFailed.log")
        if os.path.exists(failed):
            names = [line.split(":", 1)[1].strip() for line in open(failed) if ":" in line]
    else:
        xml = log + ".xml"
        if os.path.exists(xml):
            for case in ET.parse(xml).iter("testcase"):
                if case.find("failure") is not None:
                    names.append(case.get("classname") + "." + case.get("name"))
    return names


def run_stages(scratch, timeout, full, logs, label):
    caught = []
    for stage, command in STAGES:
        log = os.path.join(logs, f"{label}.{stage}.log")
        argv = list(command)
        if argv[0] != "ctest":
            argv += ["--gtest_output=xml:" + log + ".xml"]
            if os.path.exists(log + ".xml"):
                os.remove(log + ".xml")
        rc = run(argv, scratch, timeout, log)
        if rc == 0:
            continue
        names = failed_tests(stage, command, scratch, log) if rc != "timeout" else []
        caught.append((stage, "timeout" if rc == "timeout" else names or [f"exit {rc}"]))
        if not full:
            break
    return caught


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("names", nargs="*", help="mutations to plant (default: all)")
    parser.add_argument("--list", action="store_true", help="list the mutations and exit")
    parser.add_argument("--full", action="store_true", help="run every stage, not only up to the first that catches")
    parser.add_argument("--timeout", type=int, default=900, help="seconds per stage (default 900)")
    parser.add_argument("--keep", action="store_true", help="keep the scratch copy")
    parser.add_argument("--scratch", help="reuse this scratch folder (already copied and built)")
    parser.add_argument("--stages", help="only these stages, comma-separated (default: all): " +
                        ", ".join(name for name, _ in STAGES))
    parser.add_argument("--ctest-regex", help="the ctest stage's -R (default: every GL test, as the suite)")
    parser.add_argument("--gtest-filter", help="only the GoogleTest cases matching this positive filter, in each "
                        "GoogleTest stage (for a quick look at the tests written for a mutation)")
    parser.add_argument("--define", action="append", default=[], metavar="NAME=VALUE",
                        help="a cache entry for the scratch build, e.g. PHONGD_TEST_CONTAINERS=OFF (repeatable)")
    args = parser.parse_args()

    if args.stages:
        wanted = args.stages.split(",")
        unknown_stages = set(wanted) - {name for name, _ in STAGES}
        if unknown_stages:
            print("unknown stages: " + ", ".join(sorted(unknown_stages)), file=sys.stderr)
            return 2
        STAGES[:] = [stage for stage in STAGES if stage[0] in wanted]
    if args.ctest_regex:
        for _, command in STAGES:
            if command[0] == "ctest":
                command[command.index("-R") + 1] = args.ctest_regex
    if args.gtest_filter:
        for stage, command in STAGES:
            if command[0] == "ctest":
                continue
            given = [a for a in command if a.startswith("--gtest_filter=")]
            own = given[0][len("--gtest_filter="):] if given else ""
            if own and not own.startswith("-"):
                # GoogleTest cannot intersect two positive filters.
                print(f"--gtest-filter cannot narrow stage {stage} ({own}); leave it out with --stages", file=sys.stderr)
                return 2
            if given:
                command[command.index(given[0])] = "--gtest_filter=" + args.gtest_filter + own
            else:
                command.append("--gtest_filter=" + args.gtest_filter)
    if args.list:
        for mutation in MUTATIONS:
            print(f"{mutation['name']:40} {mutation['file']:36} {mutation['why']}")
        return 0
    unknown = set(args.names) - {x["name"] for x in MUTATIONS}
    if unknown:
        print("unknown mutations: " + ", ".join(sorted(unknown)), file=sys.stderr)
        return 2
    # In the order given, so that a run cut short has done the ones asked for first.
    by_name = {x["name"]: x for x in MUTATIONS}
    chosen = [by_name[name] for name in dict.fromkeys(args.names)] if args.names else MUTATIONS

    scratch = args.scratch or tempfile.mkdtemp(prefix="phongd-mutate-")
    logs = os.path.join(scratch, "mutation-logs")
    if not args.scratch:
        copy_tree(scratch)
    os.makedirs(logs, exist_ok=True)
    print(f"scratch copy: {scratch} (logs in {logs})", flush=True)

    # Every planted text must be there, exactly once, before anything is built.
    for mutation in chosen:
        text = open(os.path.join(scratch, mutation["file"])).read()
        count = text.count(mutation["original"])
        if count != 1:
            print(f"{mutation['name']}: the original text occurs {count} times in {mutation['file']}", file=sys.stderr)
            return 2

    def build(label):
        log = os.path.join(logs, f"{label}.build.log")
        if not os.path.exists(os.path.join(scratch, "build/CMakeCache.txt")):
            configure = ["cmake", "-S", ".", "-B", "build", "-DCMAKE_BUILD_TYPE=Release"] + ["-D" + d for d in args.define]
            if run(configure, scratch, args.timeout, log) != 0:
                return False
        return run(["cmake", "--build", "build", "-j" + JOBS, "--target"] + TARGETS, scratch, args.timeout, log) == 0

    start = time.time()
    if not build("baseline"):
        print("the unmutated copy does not build; see baseline.build.log", file=sys.stderr)
        return 1
    baseline = run_stages(scratch, args.timeout, True, logs, "baseline")
    if baseline:
        print(f"the unmutated copy fails: {baseline}; fix that first", file=sys.stderr)
        return 1
    print(f"baseline: builds and passes ({time.time() - start:.0f} s)", flush=True)

    rows = []
    for mutation in chosen:
        path = os.path.join(scratch, mutation["file"])
        original = open(path).read()
        began = time.time()
        try:
            open(path, "w").write(original.replace(mutation["original"], mutation["replacement"]))
            if not build(mutation["name"]):
                result = ("no build", "the mutation does not compile")
            else:
                caught = run_stages(scratch, args.timeout, args.full, logs, mutation["name"])
                if caught:
                    by = "; ".join(f"{stage}: " + (names if names == "timeout" else ", ".join(names[:4]) +
                                                  (f" (+{len(names) - 4})" if len(names) > 4 else ""))
                                   for stage, names in caught)
                    result = ("caught", by)
                else:
                    result = ("NOT caught", "")
        finally:
            open(path, "w").write(original)
        rows.append((mutation, result))
        print(f"{mutation['name']}: {result[0]} {result[1]} ({time.time() - began:.0f} s)", flush=True)

    print("\n| mutation | file | planted | result | caught by |")
    print("|---|---|---|---|---|")
    for mutation, (verdict, by) in rows:
        print(f"| {mutation['name']} | {mutation['file']} | {mutation['why']} | {verdict} | {by} |")
    missed = [mutation["name"] for mutation, (verdict, _) in rows if verdict == "NOT caught"]
    print(f"\n{len(rows) - len(missed)} of {len(rows)} caught ({time.time() - start:.0f} s)")
    if not args.keep and not args.scratch:
        shutil.rmtree(scratch, ignore_errors=True)
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
