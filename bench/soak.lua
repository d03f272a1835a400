-- wrk script for the soak: the trajectory targets of TARGETS, and one upload (POST /v1/demos of
-- the CSV in UPLOAD, with a comment line that cycles through 20 variants: content addressing
-- stores each once, each upload still creates a demo and runs its job) every UPLOAD_EVERY requests.
local targets, counter, sent = {}, 0, 0
local every = tonumber(os.getenv("UPLOAD_EVERY") or "1000")
local csv
init = function(args)
  for line in io.lines(os.getenv("TARGETS")) do targets[#targets + 1] = line end
  local f = io.open(os.getenv("UPLOAD"), "rb")
  csv = f:read("*a")
  f:close()
  counter = math.random(#targets)
end
request = function()
  sent = sent + 1
  if sent % every == 0 then
    local body = "# variant " .. (sent / every) % 20 .. "\n" .. csv
    return wrk.format("POST", "/v1/demos?format=csv&reuse=false", {["Content-Type"] = "text/csv"}, body)
  end
  counter = counter % #targets + 1
  return wrk.format("GET", targets[counter])
end
done = function(summary, latency, requests)
  io.write(string.format("wrk: %d requests, %d errors (status %d, connect %d, read %d, write %d, timeout %d), p50 %.2f ms, p99 %.2f ms, p99.9 %.2f ms, max %.2f ms\n",
    summary.requests, summary.errors.status + summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout,
    summary.errors.status, summary.errors.connect, summary.errors.read, summary.errors.write, summary.errors.timeout,
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, latency:percentile(99.9) / 1000, latency.max / 1000))
end
