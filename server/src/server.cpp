#include "ts/server/server.h"

#include <malloc.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#if TS_BUILD_HTTP
#include "ts/http/http_listener.h"
#endif
#include "ts/metrics/prometheus.h"
#include "ts/metrics/registry.h"
#include "ts/mutex.h"
#include "ts/net/asio.h"
#include "ts/net/connection_registry.h"
#include "ts/net/listener.h"
#include "ts/net/request_log.h"
#include "ts/proto/envelope.h"
#include "ts/server/limits.h"
#include "ts/service/experiment_cache.h"
#include "ts/service/field_model_cache.h"
#include "ts/service/service.h"
#include "ts/store/experiment_store.h"
#include "ts/stream/server_clock.h"
#include "ts/stream/stream_server.h"
#include "ts/work/fair_scheduler.h"

namespace ts::server {
namespace {

namespace asio = boost::asio;
namespace v1 = ::tunnelsight::v1;
using Clock = std::chrono::steady_clock;

// The keyframe writers' nice value (absolute: setpriority sets it, it does not add to it).
constexpr int kWriterNice = 10;

// How long network threads get to finish on their own once every session is closed.
constexpr std::chrono::seconds kIoStopGrace{2};

std::string HostPort(const asio::ip::tcp::endpoint& ep) {
  const std::string host = ep.address().to_string();
  return (ep.address().is_v6() ? "[" + host + "]" : host) + ":" + std::to_string(ep.port());
}

#if TS_BUILD_HTTP
// The install's share/tunnelsight/web, beside bin/ (where the package puts the page); a
// tunnelsight-server run from its build folder, where nothing is installed, serves its source
// tree's built page.
std::filesystem::path DefaultWebRoot() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  auto installed = (exe.parent_path() / "../share/tunnelsight/web").lexically_normal();
  if (std::filesystem::is_directory(installed, ec)) return installed;
  const std::filesystem::path built = TS_BUILT_WEB_ROOT;
  const bool in_build_folder = exe.filename() == "tunnelsight-server" && exe.string().starts_with(TS_BUILD_DIR);
  return in_build_folder && std::filesystem::is_directory(built, ec) ? built : installed;
}
#endif

int WorkerCount(int asked) {
  if (asked > 0) return asked;
  return std::max(2, static_cast<int>(std::thread::hardware_concurrency()));
}

}  // namespace

// Members are declared in dependency order, so they are destroyed in the reverse one: the network
// (which calls the stream server and the service through the workers) goes before them, the
// service before the store, and the registry outlives every session.
struct Server::Impl {
  ServerConfig config;
  // Every request the sessions answer (SessionOptions::observe): ServerStatusReply and MetricsText.
  std::shared_ptr<metrics::Registry> request_metrics = std::make_shared<metrics::Registry>();
  std::unique_ptr<store::ExperimentStore> store;
  std::unique_ptr<service::Service> service;
  std::unique_ptr<stream::StreamServer> streams;
  std::shared_ptr<net::ConnectionRegistry> registry = std::make_shared<net::ConnectionRegistry>();
  // The keyframe writers' io_contexts, one thread each: before `io`, so that sessions (whose second
  // descriptors they hold) are all gone before they are.
  std::vector<std::unique_ptr<asio::io_context>> bulk_io;
  std::vector<asio::executor_work_guard<asio::io_context::executor_type>> bulk_work;
  std::vector<std::thread> bulk_threads;
  std::atomic<std::size_t> next_writer{0};  // the writer the next session takes
  asio::io_context io;
  std::optional<asio::executor_work_guard<asio::io_context::executor_type>> work{io.get_executor()};
  // After the io_context, so that tasks a forced stop abandoned (holding sessions, sockets and
  // strands) are destroyed while it still exists. Two lanes (stream_server.h): requests, streaming.
  std::unique_ptr<work::FairScheduler> request_workers;
  std::unique_ptr<asio::thread_pool> stream_workers;
  std::shared_ptr<net::Listener> listener;
  // The sessions' options, shared by TCP and WebSocket sessions; the web and metrics listeners (null
  // when off).
  std::shared_ptr<const net::SessionOptions> session_options;
#if TS_BUILD_HTTP
  std::shared_ptr<http::HttpListener> http_listener;
  std::shared_ptr<http::HttpListener> metrics_listener;
#endif
  std::vector<std::thread> io_threads;
  ts::Mutex io_mu;
  ts::CondVar io_done;
  int io_running GUARDED_BY(io_mu) = 0;
  bool shut_down = false;
  // glibc keeps freed heap memory for reuse, so a burst of large replies to clients that left would
  // stay the server's for good: every second, when the bytes queued and buffered have fallen by 8 MiB
  // or more from their high since the last trim, the heap is trimmed. On a strand of its own.
  asio::steady_timer trim_timer{asio::make_strand(io)};
  std::size_t trim_high = 0;
  bool trimming = true;  // on the timer's strand

  void TrimAfterBursts() {
    if (!trimming) return;
    const std::size_t used = config.session.inbound_budget->used() + config.session.outbound_budget->used();
    trim_high = std::max(trim_high, used);
    if (trim_high - used >= (std::size_t{8} << 20)) {
      (void)::malloc_trim(0);
      trim_high = used;
    }
    trim_timer.expires_after(std::chrono::seconds(1));
    trim_timer.async_wait([this](const boost::system::error_code& ec) {
      if (!ec) TrimAfterBursts();
    });
  }

  // After an import or delete: the service has already dropped the experiment from its caches
  // (which the scenes share); the frame cache forgets its frames.
  void ExperimentChanged(const std::string& name) {
    if (streams) streams->ExperimentChanged(name);
  }

  // A live experiment grew or closed: its scenes follow (the stream server only posts work here).
  void LivePublished(const std::string& name, const service::LivePublication& publication) {
    if (streams) streams->LivePublished(name, publication);
  }

  // Runs `context` until it has no more work. No exception may end a thread silently: it is logged
  // and the thread keeps serving.
  void Run(asio::io_context& context, const char* thread) {
    for (;;) {
      try {
        context.run();
        return;
      } catch (const std::exception& e) {
        if (config.session.log) config.session.log(std::string(thread) + ": unexpected exception: " + e.what());
      }
    }
  }

  // The keyframe writers yield to everything else of the server under contention (nice 10): their
  // work is bulk and sent ahead of need, while a reply or a seek's keyframe is waited for (the
  // latency under load in docs/bench/server-throughput.md). Raising a thread's nice value needs no
  // privilege; a refusal leaves it at the server's own.
  void RunBulk(asio::io_context& writer) {
    (void)::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), kWriterNice);
    Run(writer, "keyframe writer");
  }

  void RunIo() {
    Run(io, "network thread");
    ts::MutexLock lock(io_mu);
    --io_running;
    io_done.notify_all();
  }
};

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() { Shutdown(); }

Result<std::unique_ptr<Server>> Server::Start(ServerConfig config) {
  std::error_code fs_ec;
  if (!config.create_db && !std::filesystem::is_regular_file(config.db_file, fs_ec)) {
    return Status::NotFound("no database at '" + config.db_file.string() +
                            "' (create one with `tunnelsight import`, or start with --create-db)");
  }
  boost::system::error_code ec;
  const asio::ip::address address = asio::ip::make_address(config.host, ec);
  if (ec) return Status::InvalidArgument("--listen: '" + config.host + "' is not an IP address");

  // Budgets and the connection limit the config leaves unset get their defaults (ts/server/limits.h).
  ApplyDefaultLimits(config.session, (!config.session.tls && config.write_threads > 0) ? 2 : 1);

  auto impl = std::make_unique<Impl>();
  // Exclusive: a second server on the file is refused, since each keeps caches of what it serves.
  store::OpenOptions open_options;
  open_options.create_in_empty_file = config.create_db;
  open_options.exclusive = true;
  auto store = store::ExperimentStore::Open(config.db_file, open_options);
  if (!store.ok()) return store.status();  // its message names the file
  impl->store = std::move(store).value();
  if (const auto& backup = impl->store->migration_backup(); backup && config.session.log) {
    config.session.log(net::FormatLogEvent(
        net::LogLevel::kInfo, "database '" + config.db_file.string() + "' was backed up to '" + backup->file.string() +
                                  "' before its migration from schema " + std::to_string(backup->from_version) +
                                  " to " + std::to_string(backup->to_version)));
  }
  service::ServiceOptions service_options;
  service_options.connections = [registry = impl->registry] { return registry->size(); };
  service_options.request_metrics = impl->request_metrics;
  config.session.observe = [registry = impl->request_metrics,
                            also = std::move(config.session.observe)](const net::RequestLogEntry& entry) {
    registry->Observe(entry.kind, entry.outcome, entry.duration_ms);
    if (also) also(entry);
  };
  // Told after an import or delete changed an experiment, on a worker, while the server runs.
  service_options.experiment_changed = [raw = impl.get()](const std::string& name) { raw->ExperimentChanged(name); };
  service_options.live_published = [raw = impl.get()](const std::string& name,
                                                      const service::LivePublication& publication) {
    raw->LivePublished(name, publication);
  };
  impl->service = std::make_unique<service::Service>(*impl->store, std::move(service_options));
  const auto threads_per_pool = static_cast<std::size_t>(WorkerCount(config.worker_threads));
  work::SchedulerOptions scheduler;
  scheduler.run_slots = threads_per_pool;
  impl->request_workers = std::make_unique<work::FairScheduler>(scheduler);
  impl->stream_workers = std::make_unique<asio::thread_pool>(threads_per_pool);
  if (config.session.server_version == net::SessionOptions{}.server_version) {
    config.session.server_version = std::string("tunnelsight-server/") + TS_VERSION;
  }

  // Requests run on the fair scheduler, a lane per connection (ts/work/fair_scheduler.h); frames
  // and encodings on the streaming pool. The session's `done` posts the reply back to its strand.
  // Scene, session and clock requests are the stream server's; the rest go on to the service with
  // the connection's role.
  auto post_to = [](asio::thread_pool* workers) {
    return [workers](std::function<void()> task) {
      asio::post(*workers, [task = std::move(task)] {
        try {
          task();
        } catch (const std::exception&) {
          // Tasks answer their own errors; one that still throws (bad_alloc) must not end a worker.
        }
      });
    };
  };
  // Scenes and queries share one experiment cache and one field-model cache: an experiment is
  // loaded, and its interpolation prepared, once.
  impl->streams = std::make_unique<stream::StreamServer>(*impl->service, impl->service->cache(), impl->service->models(),
                                                         stream::StreamServer::Lanes{impl->request_workers->Lanes(),
                                                                                     post_to(impl->stream_workers.get())},
                                                         stream::MonotonicClock().AsFunction(), config.stream);
  config.session.bulk_io = nullptr;
  for (int i = 0; i < config.write_threads; ++i) {
    // Run by one thread (the hint): Asio then never hands its work to another.
    auto& writer = impl->bulk_io.emplace_back(std::make_unique<asio::io_context>(1));
    impl->bulk_work.push_back(asio::make_work_guard(*writer));
  }
  if (!impl->bulk_io.empty()) {
    // Sessions take the writers in turn.
    config.session.bulk_io = [raw = impl.get()] { return raw->bulk_io[raw->next_writer++ % raw->bulk_io.size()].get(); };
  }
  impl->session_options = std::make_shared<const net::SessionOptions>(config.session);
  auto listener = net::Listener::Open(impl->io, asio::ip::tcp::endpoint(address, config.port), impl->streams->Factory(),
                                      impl->session_options, impl->registry);
  if (!listener.ok()) return listener.status();
  impl->listener = std::move(listener).value();
  impl->config = std::move(config);
  impl->listener->Start();
  asio::post(impl->trim_timer.get_executor(), [raw = impl.get()] { raw->TrimAfterBursts(); });

  for (auto& writer : impl->bulk_io) {
    impl->bulk_threads.emplace_back([raw = impl.get(), io = writer.get()] { raw->RunBulk(*io); });
  }
  const int n = std::max(1, impl->config.io_threads);
  {
    ts::MutexLock lock(impl->io_mu);  // no io thread runs yet: only for the analysis
    impl->io_running = n;
  }
  for (int i = 0; i < n; ++i) impl->io_threads.emplace_back([raw = impl.get()] { raw->RunIo(); });
  std::unique_ptr<Server> server(new Server(std::move(impl)));
  TS_RETURN_IF_ERROR(server->StartWeb());  // a failure shuts the server down again
  return server;
}

std::size_t Server::max_connections() const { return impl_->config.session.max_connections; }

std::uint16_t Server::port() const { return impl_->listener->local_endpoint().port(); }

std::string Server::address() const { return HostPort(impl_->listener->local_endpoint()); }

std::string Server::MetricsText() const {
  metrics::Snapshot snapshot = impl_->service->StatusSnapshot();
  snapshot.stream = impl_->streams->facts();
  return metrics::PrometheusText(snapshot);
}

// --http: the page's files and /ws, whose sessions are the TCP ones (the same options, handler factory
// and registry, so --max-connections counts both); --metrics: GET /metrics alone.
Status Server::StartWeb() {
#if TS_BUILD_HTTP
  Impl& s = *impl_;
  auto open = [&s](const ServerConfig::Endpoint& at, http::HttpOptions options,
                   const char* flag) -> Result<std::shared_ptr<http::HttpListener>> {
    options.log = s.config.session.log;
    // Page connections are bounded as sessions are, so that idle ones cannot take every descriptor.
    options.max_connections = s.config.session.max_connections;
    boost::system::error_code ec;
    const asio::ip::address address = asio::ip::make_address(at.host, ec);
    if (ec) return Status::InvalidArgument(std::string(flag) + ": '" + at.host + "' is not an IP address");
    auto listener = http::HttpListener::Open(s.io, asio::ip::tcp::endpoint(address, at.port), std::move(options), flag);
    if (listener.ok()) (*listener)->Start();
    return listener;
  };
  if (s.config.http) {
    http::HttpOptions options;
    std::error_code fs_ec;
    if (!s.config.web_root.empty() && !std::filesystem::is_directory(s.config.web_root, fs_ec)) {
      return Status::NotFound("--web-root: no folder '" + s.config.web_root.string() + "'");
    }
    options.static_root = s.config.web_root.empty() ? DefaultWebRoot() : s.config.web_root;
    options.missing_root_hint = "no web page is installed at '" + options.static_root.string() +
                                "': install tunnelsight's web files there, or start the server with --web-root DIR";
    options.max_message_bytes = s.config.session.max_message_bytes;
    options.tls = s.config.session.tls;
    options.websocket = [factory = s.streams->Factory(), session = s.session_options,
                         registry = s.registry](std::shared_ptr<net::SessionTransport> transport) {
      std::make_shared<net::Session>(std::move(transport), factory, session, registry)->Start();
    };
    auto listener = open(*s.config.http, std::move(options), "--http");
    if (!listener.ok()) return listener.status();
    s.http_listener = std::move(listener).value();
  }
  if (s.config.metrics) {
    http::HttpOptions options;
    options.routes["/metrics"] =
        http::Route{std::string(metrics::kPrometheusContentType), [this] { return MetricsText(); }};
    auto listener = open(*s.config.metrics, std::move(options), "--metrics");
    if (!listener.ok()) return listener.status();
    s.metrics_listener = std::move(listener).value();
  }
  return Status::Ok();
#else
  if (impl_->config.http || impl_->config.metrics)
    return Status::InvalidArgument("--http and --metrics: this build has no web listeners (TS_BUILD_HTTP=OFF)");
  return Status::Ok();
#endif
}

std::string Server::http_address() const {
#if TS_BUILD_HTTP
  if (impl_->http_listener) return HostPort(impl_->http_listener->local_endpoint());
#endif
  return {};
}

std::string Server::metrics_address() const {
#if TS_BUILD_HTTP
  if (impl_->metrics_listener) return HostPort(impl_->metrics_listener->local_endpoint());
#endif
  return {};
}

void Server::ReauthenticateAll() { impl_->registry->ReauthenticateAll(); }

void Server::Shutdown() {
  Impl& s = *impl_;
  if (s.shut_down) return;
  s.shut_down = true;

  s.listener->Close();
#if TS_BUILD_HTTP
  if (s.http_listener) s.http_listener->Close();
  if (s.metrics_listener) s.metrics_listener->Close();
#endif
  s.registry->DrainAll();
  const bool drained = s.registry->WaitUntilEmpty(Clock::now() + s.config.shutdown_grace);
  if (!drained) s.registry->StopAll();
  // No scene wakes up by itself any more: once the last task is done, nothing posts to the workers.
  s.streams->Shutdown();
  // After a drain nothing is queued; after a forced stop, queued requests are dropped unanswered.
  // Requests first: one may still book streaming work (a scene's first keyframe) as it finishes.
  s.request_workers->Stop(/*drain=*/drained);
  if (!drained) s.stream_workers->stop();
  s.stream_workers->join();

  // The keyframe writers, while the network threads still run to take their last completions:
  // once every session is closed (its socket shut down) a write in flight fails at once.
  const bool closed = drained || s.registry->WaitUntilEmpty(Clock::now() + s.config.shutdown_grace);
  s.bulk_work.clear();
  if (!closed) {
    for (auto& writer : s.bulk_io) writer->stop();
  }
  for (auto& t : s.bulk_threads) t.join();
  s.bulk_threads.clear();

  asio::post(s.trim_timer.get_executor(), [&s] {
    s.trimming = false;
    s.trim_timer.cancel();
  });
  s.work.reset();
  {
    ts::MutexLock lock(s.io_mu);
    if (!s.io_done.wait_for(lock, kIoStopGrace, [&]() REQUIRES(s.io_mu) { return s.io_running == 0; })) s.io.stop();
  }
  for (auto& t : s.io_threads) t.join();
  s.io_threads.clear();
}

}  // namespace ts::server
