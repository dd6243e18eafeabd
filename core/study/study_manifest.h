// A planned study on disk: <dir>/manifest.json lists the runs; each run has a folder
// <dir>/runs/<id>/ holding its resolved scene (scene.json), the optimizer's output (out/), its
// log (log.txt) and its records (started.json, result.json; see run_record.h). The id is a
// hash of the resolved scene, so the same variant always gets the same folder.
#ifndef DEFORMPLAN_CORE_STUDY_STUDY_MANIFEST_H_
#define DEFORMPLAN_CORE_STUDY_STUDY_MANIFEST_H_

#include <string>
#include <utility>
#include <vector>

#include "core/base/status.h"
#include "core/study/study_spec.h"

namespace deformplan {

struct StudyRun {
  int index;       // Position in the manifest, 0-based.
  std::string id;  // 16 hex digits: FNV-1a 64 of the resolved scene's JSON text.
  std::vector<std::pair<std::string, std::string>> overrides;  // (key, JSON text of the value).
};

struct StudyManifest {
  std::string dir;         // The study folder (as given, not resolved).
  std::string study_file;  // The study file it was planned from.
  std::string rank_by;
  RankGoal rank_goal;
  std::vector<std::string> keys;  // The varied keys, in the study's order.
  std::vector<StudyRun> runs;

  std::string RunFolder(const StudyRun& run) const { return dir + "/runs/" + run.id; }
  std::string SceneFile(const StudyRun& run) const { return RunFolder(run) + "/scene.json"; }
  std::string OutFolder(const StudyRun& run) const { return RunFolder(run) + "/out"; }
};

// Expands `spec`, loads every variant through the scene schema (a rejected value names the
// study file and key), and writes the resolved scenes and the manifest into `dir` (created).
// Nothing is written unless every variant is valid. Planning the same study into the same
// folder again is a no-op; a different study there is an error, so results are never mixed.
StatusOr<StudyManifest> PlanStudy(const StudySpec& spec, const std::string& dir);

// Reads <dir>/manifest.json; the error names the file and the field at fault.
StatusOr<StudyManifest> LoadStudyManifest(const std::string& dir);

}  // namespace deformplan

#endif  // DEFORMPLAN_CORE_STUDY_STUDY_MANIFEST_H_
