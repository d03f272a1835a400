#!/usr/bin/env bash
# The layers are held by the build (cmake/exports.cmake): each probe target links one library and
# includes a header of a layer above it, and must fail to compile naming that header; the control
# probe includes its own library's header and must compile. Usage: check_layers.sh BUILD_DIR
set -uo pipefail
build=$1
root=$(cd "$(dirname "$0")/../.." && pwd)
fail=0
# The controls: a library's own header, and a folder's own header where its sub-folders are
# targets of their own (exported one header at a time, cmake/exports.cmake).
for control in own_header own_root_header; do
  if out=$(cmake --build "$build" --target layer_probe_$control 2>&1); then
    echo "ok   $control: a library's own header compiles"
  else
    echo "FAIL the control probe $control does not compile:"; echo "$out" | tail -5; fail=1
  fi
done
for probe in core_includes_learn:learn/dmp/rollout.hpp learn_includes_storage:storage/skill_store.hpp \
             promp_includes_features:learn/features/learn_from.hpp \
             avoidance_includes_plan:plan/limited_rollout.hpp dmp_includes_avoidance:learn/avoidance/obstacle_coupling.hpp \
             storage_includes_server:server/app/app.hpp sim_includes_server:server/app/app.hpp \
             robot_includes_sim:sim/panda_sim.hpp robot_includes_server:server/app/app.hpp server_includes_sim:sim/panda_sim.hpp \
             http_includes_app:server/app/app.hpp metrics_includes_http:server/http/api.hpp \
             data_includes_http:server/http/api.hpp data_includes_jobs:server/jobs/jobs.hpp \
             jobs_includes_http:server/http/api.hpp jobs_includes_app:server/app/app.hpp \
             app_includes_routes:server/routes/routes.hpp app_includes_transport:server/transport/http_server.hpp \
             transport_includes_routes:server/routes/routes.hpp routes_includes_transport:server/transport/http_server.hpp \
             routes_includes_grpc:server/grpc/grpc_face.hpp \
             geometry_includes_core:core/hand_track.hpp core_values_includes_json:core/json/json_codec.hpp \
             core_values_includes_plot:core/plot/svg_plot.hpp csv_includes_json:core/json/json_codec.hpp \
             plot_includes_json:core/json/json_codec.hpp storage_interface_includes_sql:storage/sql/sql_store.hpp \
             sql_includes_sqlite:storage/sqlite/sqlite_store.hpp sql_includes_open_store:storage/open_store.hpp \
             sqlite_includes_postgres:storage/postgres/postgres_store.hpp app_includes_sqlite:storage/sqlite/sqlite_store.hpp \
             features_hand_includes_track:learn/features/track/gap_filling.hpp \
             features_track_includes_hand:learn/features/hand/hand_features.hpp \
             features_hand_includes_features:learn/features/learn_from.hpp \
             client_support_includes_commands:client/commands/commands.hpp \
             commands_includes_server:client/commands/server/server_calls.hpp; do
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
