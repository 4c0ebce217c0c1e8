#pragma once
// The Raycaster panel's own settings declared once (camera, resolution, dragging), and what is derived from
// them together with the core's render table (vislab/render/settings_fields.h).
#include <cstddef>
#include <span>
#include <string>

#include "settings/state.h"
#include "vislab/render/volume_camera.h"
#include "vislab/util/fields.h"
#include "vislab/volume/volume.h"

namespace vislab::app {

using RaycasterField = fields::Field<RaycasterSettings>;

// The RaycasterSettings fields besides `render` and the TFs and paths (those are written out in session.cpp).
std::span<const RaycasterField> raycasterFields();

// What `vislab render` assumes when an option is not given: the core's RenderSettings{} (jitter off) and the
// camera at azimuth 0, elevation 0, zoom 1, perspective.
RaycasterSettings commandLineDefaults();

// The camera of the volume view and of `vislab render` for a w x h image of a volume (geometry, dims): the
// ParaView-style camera when its position and focal point differ, else the view along a world axis (`view`: "+x" ...
// "-z") or the orbit angles, both around the centre of v's world box.
render::VolumeCamera volumeCamera(const RaycasterSettings& rs, const volume::Geometry& g, glm::ivec3 dims, int w, int h,
                                  const std::string& view = "");

// Back to the default orbit camera (angles, zoom), the ParaView-style camera and clipping range cleared.
void resetVolumeCamera(RaycasterSettings& rs);

// The `vislab render` line that makes the same picture as the volume view at w x h ("same picture as").
std::string renderCommand(const RaycasterSettings& rs, int w, int h);

// A hash of every setting that changes the picture (fields::kImage of both tables, the TFs, the back end).
size_t renderSettingsKey(const RaycasterSettings& rs);

}  // namespace vislab::app
