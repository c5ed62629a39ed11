-- wrk: POST the scene in $SCENE to the URL, and count the answers by status
-- (wrk itself reports only "non-2xx"). Printed once, summed over the threads.
local scene = io.open(os.getenv("SCENE") or "docs/textbook-sphere.json"):read("*a")
wrk.method = "POST"
wrk.body = scene
wrk.headers["Content-Type"] = "application/json"

local threads = {}
function setup(thread) table.insert(threads, thread) end

s200, s503, s504, s5xx, sother = 0, 0, 0, 0, 0
function response(status, headers, body)
  if status == 200 then s200 = s200 + 1
  elseif status == 503 then s503 = s503 + 1
  elseif status == 504 then s504 = s504 + 1
  elseif status >= 500 then s5xx = s5xx + 1
  else sother = sother + 1 end
end

function done(summary, latency, requests)
  local total = {s200 = 0, s503 = 0, s504 = 0, s5xx = 0, sother = 0}
  for _, thread in ipairs(threads) do
    for key, _ in pairs(total) do total[key] = total[key] + thread:get(key) end
  end
  io.write(string.format("statuses: 200=%d 503=%d 504=%d other5xx=%d other=%d\n",
                         total.s200, total.s503, total.s504, total.s5xx, total.sother))
  io.write(string.format("errors: connect=%d read=%d write=%d timeout=%d status=%d\n",
                         summary.errors.connect, summary.errors.read, summary.errors.write,
                         summary.errors.timeout, summary.errors.status))
  io.write(string.format("latency_ms: p50=%.1f p99=%.1f\n", latency:percentile(50) / 1000, latency:percentile(99) / 1000))
end
