// The output section: frames, previews, checkpoints, the renderer
// (output.render, with its camera, light and sky) and the exporters.
#include "wisp/params.h"
#include "wisp/scene.h"

namespace wisp::params {
namespace {

constexpr std::string_view kPreviewColors[] = {"temperature", "composition"};
constexpr std::string_view kLights[] = {"directional", "point"};
constexpr std::string_view kVideos[] = {"", "mp4", "gif"};
constexpr std::string_view kVtkFormats[] = {"vtp", "vtu"};

// [width, height], read by read_pixel_size().
constexpr std::string_view kPixelSize = R"({
  "type": "array", "items": {"type": "integer", "minimum": 16, "maximum": 8192}, "minItems": 2, "maxItems": 2,
  "default": [640, 480]})";

using CA = CameraDef;
constexpr Param kCamera[] = {
    param<&CA::position>("position", "m", "the camera's position").with(kRequired),
    param<&CA::target>("target", "m", "the point it looks at").with(kRequired),
    param<&CA::fov>("fov", "degrees", "the vertical field of view").range(between(1, 170)),
};

using R = RenderDef;
constexpr Param kLight[] = {
    param<&R::light>("type", "",
                     "`\"directional\"` (the sun: parallel rays along `direction`) or `\"point\"` (a lamp at "
                     "`position`, falling off as 1/r² from 1 m)")
        .choices(kLights),
    param<&R::light_direction>("direction", "", "the way the light travels (directional)").note("non-zero")
        .slider(-1, 1),
    param<&R::light_position>("position", "m", "the lamp's position (point)").slider(-1e4f, 1e4f),
    param<&R::light_color>("color", "linear RGB", "of the light").range(between(0, 1)),
    param<&R::light_intensity>("intensity", "", "radiance scale of the light").range(between(0, 1e6)).slider(0, 100),
};

constexpr Param kSky[] = {
    param<&R::sky_color>("color", "linear RGB", "of the sky").range(between(0, 1)),
    param<&R::sky_intensity>("intensity", "", "radiance scale of the sky").range(between(0, 1e6)).slider(0, 100),
};

}  // namespace

constexpr Table kCameraTable{"output.render.camera",
                             "Where the camera looks from and at; without it, the camera frames the domain as the "
                             "previews do.",
                             kCamera, &detail::defaults_of<CameraDef>};
constexpr Table kLightTable{"output.render.light", "The light the smoke scatters and casts shadows from.", kLight,
                            &detail::defaults_of<RenderDef>};
constexpr Table kSkyTable{"output.render.sky", "Ambient light from every side.", kSky, &detail::defaults_of<RenderDef>};

namespace {

constexpr Param kRender[] = {
    param<&R::enabled>("enabled", "", "render frames during `wisp run` (into `render/`)"),
    param<&R::every>("every", "frames", "every Nth frame, and the last").range(between(1, 1e7)),
    custom("size", "[integer, integer]", "px", "[width, height]").fragment(kPixelSize)
        .default_note("`[640, 480]`").note("each 16 to 8192"),
    section<&R::camera>("camera", kCameraTable, "where the camera looks from and at").with(kCustom)
        .derived("framed on the domain").note("see [camera](#outputrendercamera)"),
    section<nullptr>("light", kLightTable, "the light").default_note("see [light](#outputrenderlight)"),
    section<nullptr>("sky", kSkyTable, "ambient light from every side").default_note("see [sky](#outputrendersky)"),
    param<&R::background>("background", "linear RGB", "behind everything").range(between(0, 1)),
    param<&R::ground>("ground", "", "a plane at the domain's floor (min y)"),
    param<&R::ground_color>("ground_color", "linear RGB", "the ground's albedo").range(between(0, 1)),
    param<&R::voxel>("voxel", "m",
                     "the density grid's voxel; 0 = half the particle spacing. The grid covers the smoke (not the "
                     "domain) and holds at most 64 M voxels: a finer one is coarsened to fit")
        .range(between(0, 10)),
    param<&R::step>("step", "voxels", "the ray-march step").range(between(0.05, 4)),
    param<&R::shadows>("shadows", "", "shadow rays through the smoke (self-shadowing)"),
    param<&R::video>("video", "",
                     "also `render/<slug of name>.mp4` or `.gif` of the frames (needs `ffmpeg`; without it the frames "
                     "stay and a warning says so)")
        .choices(kVideos),
};

using X = ExportDef;
constexpr Param kExport[] = {
    param<&X::vdb>("vdb", "",
                   "`vdb/frame_NNNNN.vdb`: OpenVDB float grids `density` (kg/m³ of visible aerosol, a fog volume) and "
                   "`temperature` (K), and a vec3 grid `velocity` (m/s)"),
    param<&X::vtk>("vtk", "",
                   "`vtk/frame_NNNNN.vtp` (or `.vtu`): VTK XML particle files with every exported attribute, and "
                   "`vtk/frames.pvd`, the time series for ParaView"),
    param<&X::vtk_kind>("vtk_format", "", "PolyData or UnstructuredGrid").choices(kVtkFormats),
    param<&X::every>("every", "frames", "every Nth frame, and the last").range(between(1, 1e7)),
    param<&X::voxel>("voxel", "m", "the VDB grids' voxel; 0 = half the particle spacing").range(between(0, 10)),
};

}  // namespace

constexpr Table kRenderTable{"output.render",
                             "The offline volume renderer: what wisp render draws, and frames rendered during wisp run "
                             "(render/frame_NNNNN.png) when enabled.",
                             kRender, &detail::defaults_of<RenderDef>};
constexpr Table kExportTable{"output.export", "Volumes and particle files for other tools, beside the PLY frames.",
                             kExport, &detail::defaults_of<ExportDef>};

namespace {

using O = OutputDef;
constexpr Param kOutput[] = {
    param<&O::fps>("fps", "1/s", "frames per simulated second").range(above(0)),
    param<&O::frames>("frames", "",
                      "frames after frame 0. A run writes frames + 1 frame files and lasts frames / fps seconds.")
        .range(between(0, 1e7)),
    param<&O::preview_every>("preview_every", "frames", "a PNG of every Nth frame and of the last frame. 0 = no previews.")
        .range(between(0, 1e7)),
    custom("preview_size", "[integer, integer]", "px", "[width, height] of the previews").fragment(kPixelSize)
        .default_note("`[640, 480]`").note("each 16 to 8192"),
    param<&O::preview_color>("preview_color", "",
                             "what colours the particles: temperature (blue below ambient, grey at it, orange to yellow "
                             "above), or the colour of the aerosol each particle carries, mixed by mass where "
                             "compositions have mixed, as opaque as its share of the frame's densest aerosol times its "
                             "`visibility`")
        .choices(kPreviewColors),
    param<&O::checkpoint_every>("checkpoint_every", "frames",
                                "a checkpoint every N frames and at frame 0, in `checkpoints/` (see "
                                "[checkpoints](#checkpointscheckpoint_nnnnnwisp)); 0 = none")
        .range(between(0, 1e7)),
    section<&O::render>("render", kRenderTable, "the offline volume renderer's settings")
        .default_note("see [output.render](#outputrender)"),
    section<&O::exports>("export", kExportTable, "volumes and particle files for other tools")
        .default_note("see [output.export](#outputexport)"),
};

}  // namespace

constexpr Table kOutputTable{"output", "What a run writes.", kOutput, &detail::defaults_of<OutputDef>};

const Table& output_table() { return kOutputTable; }
const Table& render_table() { return kRenderTable; }
const Table& camera_table() { return kCameraTable; }
const Table& light_table() { return kLightTable; }
const Table& sky_table() { return kSkyTable; }
const Table& export_table() { return kExportTable; }

}  // namespace wisp::params
