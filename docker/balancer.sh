#!/usr/bin/env bash
# The scale-out profile's load balancer: nginx in the foreground, as a non-root user, in front of
# the mimicd replicas named in MIMIC_UPSTREAMS ("host:port host:port ..."), listening on
# MIMIC_BALANCER_PORT (8080). docker/nginx.conf.in is the configuration; this fills it in.
set -euo pipefail
servers=""
for upstream in ${MIMIC_UPSTREAMS:?MIMIC_UPSTREAMS is required (host:port ...)}; do
  servers+="    server $upstream;\n"
done
mkdir -p /tmp/nginx
sed -e "s|@PORT@|${MIMIC_BALANCER_PORT:-8080}|" -e "s|@SERVERS@|$servers|" /etc/mimic/nginx.conf.in >/tmp/nginx/nginx.conf
echo "balancer: port ${MIMIC_BALANCER_PORT:-8080} -> $MIMIC_UPSTREAMS"
exec nginx -c /tmp/nginx/nginx.conf -g 'daemon off;'
