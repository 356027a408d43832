#include "view_server.hpp"

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <csignal>

#include "tp/diagnostics.hpp"
#include "view_routes.hpp"

namespace tp::viewer {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
using tcp = asio::ip::tcp;

namespace {

constexpr auto kIdleTimeout = std::chrono::seconds(120);

// One browser connection: requests answered in turn, kept alive while the browser wants.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, const Site& site) : stream_(std::move(socket)), site_(site) {}

  void read() {
    request_ = {};
    stream_.expires_after(kIdleTimeout);
    http::async_read(stream_, buffer_, request_,
                     [self = shared_from_this()](beast::error_code ec, std::size_t) {
                       if (!ec) self->answer();
                     });
  }

 private:
  void answer() {
    Reply reply = route(site_, std::string(request_.method_string()),
                        std::string(request_.target()), std::string(request_[http::field::host]));
    if (!reply.file.empty()) {
      http::file_body::value_type body;
      beast::error_code ec;
      body.open(reply.file.c_str(), beast::file_mode::scan, ec);
      if (!ec) return send(make<http::file_body>(reply, std::move(body)));
      reply = {404, "text/plain; charset=utf-8", "cannot open the file\n", {}};
    }
    std::string body = std::move(reply.body);
    send(make<http::string_body>(reply, std::move(body)));
  }

  template <class Body>
  http::response<Body> make(const Reply& reply, typename Body::value_type body) {
    http::response<Body> res{http::status(reply.status), request_.version()};
    res.set(http::field::server, "tplan view");
    res.set(http::field::content_type, reply.content_type);
    // Results change when a run is redone into the same directory.
    res.set(http::field::cache_control, "no-store");
    res.keep_alive(request_.keep_alive());
    res.body() = std::move(body);
    res.prepare_payload();
    if (request_.method() == http::verb::head) res.body() = {};
    return res;
  }

  template <class Body>
  void send(http::response<Body>&& res) {
    auto message = std::make_shared<http::response<Body>>(std::move(res));
    const bool head = request_.method() == http::verb::head;
    auto done = [self = shared_from_this(), message](beast::error_code ec, std::size_t) {
      if (ec || message->need_eof()) {
        beast::error_code ignored;
        self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    };
    if (head) {
      auto serializer = std::make_shared<http::response_serializer<Body>>(*message);
      http::async_write_header(
          stream_, *serializer,
          [serializer, done](beast::error_code ec, std::size_t n) mutable { done(ec, n); });
      return;
    }
    http::async_write(stream_, *message, std::move(done));
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  http::request<http::string_body> request_;
  const Site& site_;
};

}  // namespace

struct ViewServer::Impl {
  Site site;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  std::unique_ptr<asio::signal_set> signals;

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec) return;  // closed by stop()
      std::make_shared<Session>(std::move(socket), site)->read();
      accept();
    });
  }
};

ViewServer::ViewServer(std::filesystem::path root, std::string page, unsigned short port)
    : impl_(std::make_unique<Impl>()) {
  impl_->site.root = std::move(root);
  impl_->site.page = std::move(page);
  const tcp::endpoint endpoint(asio::ip::address_v4::loopback(), port);
  try {
    impl_->acceptor.open(endpoint.protocol());
    impl_->acceptor.set_option(asio::socket_base::reuse_address(true));
    impl_->acceptor.bind(endpoint);
    impl_->acceptor.listen();
  } catch (const boost::system::system_error& e) {
    throw InputError("tplan view: cannot listen on 127.0.0.1:" + std::to_string(port) + ": " +
                     e.code().message() + " (choose another --port, or 0 for any free one)");
  }
  impl_->site.port = impl_->acceptor.local_endpoint().port();
  impl_->accept();
}

ViewServer::~ViewServer() = default;

unsigned short ViewServer::port() const { return impl_->site.port; }

void ViewServer::stopOnSignals() {
  impl_->signals = std::make_unique<asio::signal_set>(impl_->io, SIGINT, SIGTERM);
  impl_->signals->async_wait([this](beast::error_code ec, int) {
    if (!ec) stop();
  });
}

void ViewServer::run() { impl_->io.run(); }

void ViewServer::stop() { impl_->io.stop(); }

}  // namespace tp::viewer
