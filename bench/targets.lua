-- wrk script: cycles through the request targets in the file named by TARGETS (one per line),
-- each thread from its own offset; reports the latency percentiles at the end.
local targets = {}
local counter = 0
init = function(args)
  for line in io.lines(os.getenv("TARGETS")) do targets[#targets + 1] = line end
  counter = math.random(#targets)
end
request = function()
  counter = counter % #targets + 1
  return wrk.format("GET", targets[counter])
end
done = function(summary, latency, requests)
  io.write(string.format("wrk: %d requests, %d errors (status %d, timeout %d), p50 %.2f ms, p99 %.2f ms, max %.2f ms\n",
    summary.requests, summary.errors.status + summary.errors.connect + summary.errors.read + summary.errors.write + summary.errors.timeout,
    summary.errors.status, summary.errors.timeout,
    latency:percentile(50) / 1000, latency:percentile(99) / 1000, latency.max / 1000))
end
