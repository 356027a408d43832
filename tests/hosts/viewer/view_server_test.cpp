#include "view_server.hpp"

#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <thread>

#include "tp/diagnostics.hpp"
#include "viewer_test_dirs.hpp"

namespace tp::viewer {
namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

// A server on a free port of 127.0.0.1, serving on a thread of its own.
struct Running {
  test::TempDir dir;
  std::unique_ptr<ViewServer> server;
  std::thread thread;
  Running() {
    test_dirs::makeRun(dir.path());
    server = std::make_unique<ViewServer>(dir.path(), "<html>the page</html>", 0);
    thread = std::thread([this] { server->run(); });
  }
  ~Running() {
    server->stop();
    thread.join();
  }
};

// Two requests over one kept-alive connection, as a browser sends them.
std::vector<http::response<http::string_body>> fetch(
    unsigned short port, const std::vector<std::pair<http::verb, std::string>>& requests) {
  asio::io_context io;
  beast::tcp_stream stream(io);
  stream.connect(tcp::endpoint(asio::ip::address_v4::loopback(), port));
  std::vector<http::response<http::string_body>> out;
  for (const auto& [verb, target] : requests) {
    http::request<http::empty_body> req{verb, target, 11};
    req.set(http::field::host, "127.0.0.1:" + std::to_string(port));
    req.keep_alive(true);
    http::write(stream, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.skip(verb == http::verb::head);
    http::read(stream, buffer, parser);
    out.push_back(parser.release());
  }
  return out;
}

TEST(ViewServer, ServesThePageAndTheFilesOverOneConnection) {
  Running r;
  ASSERT_NE(r.server->port(), 0);
  const auto res = fetch(r.server->port(), {{http::verb::get, "/"},
                                            {http::verb::get, "/data/trajectory.csv"},
                                            {http::verb::head, "/data/trajectory.csv"},
                                            {http::verb::get, "/data/../secret.json"}});
  ASSERT_EQ(res.size(), 4u);
  EXPECT_EQ(res[0].result_int(), 200);
  EXPECT_EQ(res[0].body(), "<html>the page</html>");
  EXPECT_EQ(res[1].result_int(), 200);
  EXPECT_EQ(res[1].body(), test_dirs::readText(r.dir / "trajectory.csv"));
  EXPECT_EQ(res[1][http::field::cache_control], "no-store");
  EXPECT_EQ(res[2].result_int(), 200);
  EXPECT_EQ(res[2][http::field::content_length], std::to_string(res[1].body().size()));
  EXPECT_TRUE(res[2].body().empty());
  EXPECT_EQ(res[3].result_int(), 404);
}

TEST(ViewServer, ListensOnLoopbackOnly) {
  Running r;
  // The port is open on 127.0.0.1 and not on the machine's other addresses: binding the same
  // port on the wildcard address must still be possible for someone else (no SO_REUSEPORT).
  asio::io_context io;
  tcp::acceptor other(io);
  other.open(tcp::v4());
  beast::error_code ec;
  other.bind(tcp::endpoint(asio::ip::make_address("127.0.0.2"), r.server->port()), ec);
  EXPECT_FALSE(ec) << "the server holds more than 127.0.0.1: " << ec.message();
}

TEST(ViewServer, ATakenPortIsBadInputNamingIt) {
  Running r;
  try {
    ViewServer second(r.dir.path(), "x", r.server->port());
    FAIL() << "bound twice";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(std::to_string(r.server->port())), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("--port"), std::string::npos);
  }
}

}  // namespace
}  // namespace tp::viewer
