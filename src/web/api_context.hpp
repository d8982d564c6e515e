#pragma once
/// What every route group of the server shares: the options, the data directory, the scans, the
/// open device and the server's own lifecycle.

#include <atomic>
#include <functional>

#include "web/acquisition_session.hpp"
#include "web/data_dir.hpp"
#include "web/device_session.hpp"
#include "web/scan_processing.hpp"
#include "web/scan_store.hpp"
#include "web/server.hpp"

namespace httplib {
class Server;
struct Response;
}  // namespace httplib

namespace helix::web {

struct ApiContext {
  explicit ApiContext(ServerOptions o)
      : options(std::move(o)),
        data(options.data_dir),
        scans(data),
        device(data),
        acquisition(device, scans, data),
        processing(scans) {}

  ServerOptions options;
  DataDir data;
  ScanStore scans;
  DeviceSession device;
  AcquisitionSession acquisition;
  ScanProcessing processing;
  std::function<void()> request_exit;  ///< POST /api/exit: stop after the reply is sent
  std::atomic<bool> stopping{false};   ///< the server is shutting down: streams end
  std::atomic<int> event_streams{0};   ///< open /api/acquisition/events connections
};

// One function per route group (routes_*.cpp).
void add_core_routes(httplib::Server& http, ApiContext& ctx);
void add_device_routes(httplib::Server& http, ApiContext& ctx);
void add_scan_routes(httplib::Server& http, ApiContext& ctx);
void add_plan_routes(httplib::Server& http, ApiContext& ctx);
void add_acquisition_routes(httplib::Server& http, ApiContext& ctx);
void add_process_routes(httplib::Server& http, ApiContext& ctx);
void add_scan_manage_routes(httplib::Server& http, ApiContext& ctx);

/// Sends the file at `path` (streamed, not read into memory), as an attachment named
/// `download_name` when that is not empty. 404 when it is not a regular file.
void send_file(httplib::Response& res, const std::filesystem::path& path,
               const std::string& download_name);

}  // namespace helix::web
