#include "core/export/report_page.h"

#include <gtest/gtest.h>

#include <string>

namespace deformplan {
namespace {

ReportPageInputs Inputs() {
  ReportPageInputs inputs;
  inputs.title = "scenes/a<b>.json";
  inputs.gltf = R"({"asset":{"version":"2.0"},"extras":{"note":"</script><b>"}})";
  inputs.viewer_script = "window.viewerRan = true;";
  inputs.summary_json = R"({"status":"converged","cost":{"total":0.5,"eom":0.25},"frames":40})";
  inputs.plots = {
      {"Costs",
       "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>\n"}};
  return inputs;
}

TEST(ReportPage, InlinesTheAnimationPlotsAndSummary) {
  StatusOr<std::string> page = ReportPage(Inputs());
  ASSERT_TRUE(page.ok()) << page.status().message();
  const std::string& html = page.value();
  EXPECT_NE(html.find("<h1>deformplan: scenes/a&lt;b&gt;.json</h1>"), std::string::npos);
  // The glTF cannot close its script element: every '<' is \u003c.
  EXPECT_NE(html.find(R"("note":"\u003c/script>\u003cb>")"), std::string::npos);
  EXPECT_EQ(html.find("</script><b>"), std::string::npos);
  EXPECT_NE(html.find("<script>window.viewerRan = true;</script>"), std::string::npos);
  EXPECT_NE(html.find("<figure><svg xmlns=\"http://www.w3.org/2000/svg\"><rect/></svg>"),
            std::string::npos);
  EXPECT_EQ(html.find("<?xml"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>status</th><td>converged</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>cost.eom</th><td>0.25</td></tr>"), std::string::npos);
  EXPECT_NE(html.find("<tr><th>frames</th><td>40</td></tr>"), std::string::npos);
  // No external resource: nothing to fetch from a server or the network.
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("href="), std::string::npos);
}

TEST(ReportPage, LeavesOutAnAbsentSummaryAndPlots) {
  ReportPageInputs inputs = Inputs();
  inputs.summary_json.clear();
  inputs.plots.clear();
  StatusOr<std::string> page = ReportPage(inputs);
  ASSERT_TRUE(page.ok()) << page.status().message();
  EXPECT_EQ(page.value().find("<table>"), std::string::npos);
  EXPECT_EQ(page.value().find("<figure>"), std::string::npos);
}

TEST(ReportPage, RejectsAScriptThatCannotBeInlinedAndBadJson) {
  ReportPageInputs inputs = Inputs();
  inputs.viewer_script = "var s = '</script>';";
  StatusOr<std::string> page = ReportPage(inputs);
  ASSERT_FALSE(page.ok());
  EXPECT_NE(page.status().message().find("</script"), std::string::npos);
  inputs = Inputs();
  inputs.viewer_script.clear();
  EXPECT_FALSE(ReportPage(inputs).ok());
  inputs = Inputs();
  inputs.summary_json = "{ not json";
  page = ReportPage(inputs);
  ASSERT_FALSE(page.ok());
  EXPECT_EQ(page.status().message(), "summary.json: not valid JSON");
}

}  // namespace
}  // namespace deformplan
