#include "view_routes.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "viewer_test_dirs.hpp"

namespace tp::viewer {
namespace {

namespace fs = std::filesystem;

struct Served {
  test::TempDir dir;
  Site site;
  Served() {
    test_dirs::makeRun(dir / "run");
    dir.write("secret.json", "{\"password\": 1}");
    site = {dir / "run", "<html>page</html>", 8765};
  }
  Reply get(const std::string& target, const std::string& host = "127.0.0.1:8765") const {
    return route(site, "GET", target, host);
  }
};

TEST(ViewRoutes, ThePageTheListingAndTheDataFiles) {
  Served s;
  const Reply page = s.get("/");
  EXPECT_EQ(page.status, 200);
  EXPECT_EQ(page.body, "<html>page</html>");
  EXPECT_EQ(page.content_type, "text/html; charset=utf-8");
  const Reply listing = s.get("/api/listing");
  ASSERT_EQ(listing.status, 200);
  EXPECT_EQ(nlohmann::json::parse(listing.body)["kind"], "run");
  const Reply file = s.get("/data/view/manifest.json?x=1");
  EXPECT_EQ(file.status, 200);
  EXPECT_EQ(file.file, s.site.root / "view/manifest.json");
  EXPECT_EQ(file.content_type, "application/json");
  EXPECT_EQ(s.get("/data/view/layers/truth.elevation.u16").content_type,
            "application/octet-stream");
  EXPECT_EQ(s.get("/data/trajectory%2Ecsv").status, 200);
}

TEST(ViewRoutes, NothingOutsideTheDirectoryOrBesideItsDataFiles) {
  Served s;
  EXPECT_EQ(s.get("/data/../secret.json").status, 404);
  EXPECT_EQ(s.get("/data/%2e%2e/secret.json").status, 404);
  EXPECT_EQ(s.get("/data/%2E%2E%2Fsecret.json").status, 404);
  EXPECT_EQ(s.get("/data//etc/passwd").status, 404);
  EXPECT_EQ(s.get("/data/plans.png").status, 404);
  EXPECT_EQ(s.get("/data/.staging-1/summary.json").status, 404);
  EXPECT_EQ(s.get("/data/missing.json").status, 404);
  EXPECT_EQ(s.get("/data/%zz.json").status, 404);
  fs::create_symlink(s.dir / "secret.json", s.site.root / "link.json");
  EXPECT_EQ(s.get("/data/link.json").status, 404);
  EXPECT_EQ(s.get("/elsewhere").status, 404);
}

TEST(ViewRoutes, OtherHostsAndMethodsAreRefused) {
  Served s;
  EXPECT_EQ(s.get("/", "localhost:8765").status, 200);
  EXPECT_EQ(s.get("/", "127.0.0.1").status, 200);
  EXPECT_EQ(s.get("/", "").status, 200);
  EXPECT_EQ(s.get("/", "evil.example:8765").status, 403);
  EXPECT_EQ(s.get("/", "127.0.0.1:9999").status, 403);
  EXPECT_EQ(route(s.site, "POST", "/", "127.0.0.1:8765").status, 405);
  EXPECT_EQ(route(s.site, "HEAD", "/", "127.0.0.1:8765").status, 200);
}

TEST(ViewRoutes, PercentDecoding) {
  std::string out;
  EXPECT_TRUE(percentDecode("a%20b%2F", out));
  EXPECT_EQ(out, "a b/");
  EXPECT_FALSE(percentDecode("a%2", out));
  EXPECT_FALSE(percentDecode("a%g0", out));
}

}  // namespace
}  // namespace tp::viewer
