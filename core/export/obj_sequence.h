// The animation as a Wavefront OBJ sequence, one file per frame as IPC writes them: the render
// surface with its vertex normals at frame i in obj/frame_NNNN.obj (world coordinates, m,
// z up), and the static ground patch and obstacles together in obj/environment.obj.
#ifndef DEFORMPLAN_CORE_EXPORT_OBJ_SEQUENCE_H_
#define DEFORMPLAN_CORE_EXPORT_OBJ_SEQUENCE_H_

#include "core/export/export_files.h"
#include "core/export/surface_animation.h"

namespace deformplan {

// Paths are relative to the export folder; `time_step` h (s) goes into each file's header.
// environment.obj is left out when `geometry` is empty.
ExportFiles AnimationToObjSequence(const SurfaceAnimation& animation, const SceneGeometry& geometry,
                                   double time_step);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_EXPORT_OBJ_SEQUENCE_H_
