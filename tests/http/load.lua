-- load.lua - wrk: rotates valid and invalid requests; counts answers by status across threads.
local threads = {}
function setup(thread) table.insert(threads, thread) end

function init(args)
  local dir = os.getenv("LOAD_DIR")
  reqs = {}
  for line in io.lines(dir .. "/requests.txt") do
    local path, file = line:match("^(%S+) (%S+)$")
    local f = assert(io.open(dir .. "/" .. file, "rb"))
    local body = f:read("*a")
    f:close()
    table.insert(reqs, wrk.format("POST", path, {["Content-Type"] = "application/json"}, body))
  end
  counts = {}
  i = math.random(#reqs)
end

function request()
  i = i % #reqs + 1
  return reqs[i]
end

function response(status, headers, body)
  counts[status] = (counts[status] or 0) + 1
end

function done(summary, latency, requests)
  local total = {}
  for _, t in ipairs(threads) do
    for k, v in pairs(t:get("counts")) do total[k] = (total[k] or 0) + v end
  end
  for k, v in pairs(total) do io.write(string.format("status %d %d\n", k, v)) end
  local e = summary.errors
  io.write(string.format("errors connect %d read %d write %d timeout %d status %d\n",
    e.connect, e.read, e.write, e.timeout, e.status))
  io.write(string.format("latency p50 %.2f p90 %.2f p99 %.2f p99.9 %.2f ms\n",
    latency:percentile(50) / 1000, latency:percentile(90) / 1000,
    latency:percentile(99) / 1000, latency:percentile(99.9) / 1000))
  io.write(string.format("requests %d in %.1f s\n", summary.requests, summary.duration / 1e6))
end
