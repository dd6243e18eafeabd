// The tool tests' shared scene: the letter T, coarse and short (voxel resolution 6, r = 4, 8
// frames), on the ground with a height and a target task, so one outer iteration of
// deformplan_optimize takes about a second.
#ifndef DEFORMPLAN_TEST_TESTING_TINY_LETTER_T_SCENE_H_
#define DEFORMPLAN_TEST_TESTING_TINY_LETTER_T_SCENE_H_

#include <string>

namespace deformplan {
namespace testing_util {

inline std::string TinyLetterTScene() {
  return R"({
  "body": {
    "mesh": ")" DEFORMPLAN_SOURCE_DIR R"(/scenes/meshes/letter_t.obj",
    "tetrahedralization": {"method": "voxel", "resolution": 6},
    "num_modes": 4,
    "modal_derivatives": false
  },
  "environment": {"ground": {"enabled": true, "height": 0, "normal": [0, 0, 1]}},
  "horizon": {"frames": 8, "time_step": 0.04},
  "initial": {"translation": [0, 0, 0.4], "rotation": [0, 0, 0], "guess": "ballistic"},
  "task": {
    "height": {"value": 0.5, "frame": 4, "weight": 1},
    "com_target": {"point": [0.1, 0, 0.4], "frame": -1, "weight": 1}
  },
  "solver": {"outer_iterations": 1, "lm_iterations": 2, "threads": 1}
})";
}

}  // namespace testing_util
}  // namespace deformplan

#endif  // DEFORMPLAN_TEST_TESTING_TINY_LETTER_T_SCENE_H_
