#include "solvers/plan_export.h"

#include <gtest/gtest.h>

namespace deformplan {
namespace {

TEST(ParseExportFormats, ReadsAListAndAll) {
  StatusOr<std::set<ExportFormat>> formats = ParseExportFormats("obj,glb,obj", "--format");
  ASSERT_TRUE(formats.ok()) << formats.status().message();
  EXPECT_EQ(formats.value(), (std::set<ExportFormat>{ExportFormat::kGlb, ExportFormat::kObj}));
  formats = ParseExportFormats("all", "--export");
  ASSERT_TRUE(formats.ok());
  EXPECT_EQ(formats.value().size(), 4u);
}

TEST(ParseExportFormats, NamesTheFlagAndTheUnknownItem) {
  StatusOr<std::set<ExportFormat>> formats = ParseExportFormats("glb,mp4", "--export");
  ASSERT_FALSE(formats.ok());
  EXPECT_EQ(formats.status().message(),
            "--export=glb,mp4: 'mp4' is not one of glb, obj, vtu, report, all");
  EXPECT_FALSE(ParseExportFormats("", "--format").ok());
  EXPECT_FALSE(ParseExportFormats("glb,,obj", "--format").ok());
}

}  // namespace
}  // namespace deformplan
