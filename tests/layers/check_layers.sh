#!/usr/bin/env bash
# The layers are held by the build (cmake/exports.cmake): each probe target links one library and
# includes a header of a layer above it, and must fail to compile naming that header; the control
# probe includes its own library's header and must compile. Usage: check_layers.sh BUILD_DIR
set -uo pipefail
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
if out=$(cmake --build "$build" --target layer_probe_own_header 2>&1); then
  echo "ok   a library's own header compiles"
else
  echo "FAIL the control probe does not compile:"; echo "$out" | tail -5; fail=1
fi
for probe in core_includes_learn:learn/dmp/rollout.hpp learn_includes_storage:storage/skill_store.hpp \
             avoidance_includes_plan:plan/limited_rollout.hpp dmp_includes_avoidance:learn/avoidance/obstacle_coupling.hpp \
             storage_includes_server:server/app/app.hpp sim_includes_server:server/app/app.hpp \
             robot_includes_sim:sim/panda_sim.hpp robot_includes_server:server/app/app.hpp server_includes_sim:sim/panda_sim.hpp \
             http_includes_app:server/app/app.hpp metrics_includes_http:server/http/api.hpp \
             data_includes_http:server/http/api.hpp data_includes_jobs:server/jobs/jobs.hpp \
             jobs_includes_http:server/http/api.hpp jobs_includes_app:server/app/app.hpp \
             app_includes_routes:server/routes/routes.hpp app_includes_transport:server/transport/http_server.hpp \
             transport_includes_routes:server/routes/routes.hpp routes_includes_transport:server/transport/http_server.hpp \
             routes_includes_grpc:server/grpc/grpc_face.hpp; do
  name=${probe%%:*} header=${probe#*:}
  # The header must exist, or the probe would fail for having nothing to find.
  if [[ ! -f $root/$header ]]; then echo "FAIL $name: $header is not in the tree (update the probe)"; fail=1; continue; fi
  if out=$(cmake --build "$build" --target "layer_probe_$name" 2>&1); then
    echo "FAIL $name compiled: $header is visible to a layer below it"; fail=1
  elif grep -Eq "$header: No such file|'$header' file not found" <<<"$out"; then  # gcc's words, clang's
    echo "ok   $name fails to build: $header not found"
  else
    echo "FAIL $name failed for another reason:"; echo "$out" | tail -5; fail=1
  fi
done
exit $fail
