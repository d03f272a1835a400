openapi: 3.1.0
info:
  title: Mimic API
  version: "1"
  description: |
    mimicd turns a demonstration recording into versioned robot skills and serves trajectories
    for new start/goal poses. Quaternions are (w, x, y, z) everywhere; lengths are metres, times
    seconds. Every error is an RFC 9457 problem document (application/problem+json: type, title,
    status, detail) with the extensions `code` (stable, machine-readable) and `field` (what is at
    fault). When the server has a token (--token, the admin token), every write (and, with
    --token-for-reads, every read, the batch POST of trajectories included) needs
    `Authorization: Bearer <token>`: the admin token or one issued by POST /v1/tokens, whose scope
    (read, write, admin) must cover the request (else 403 insufficient_scope); /v1/tokens needs admin.
    Skill documents, trajectories, demonstrations and hand tracks are described by the JSON
    Schemas beside this file; the served /v1/openapi.json has them bundled under components.
    Any request may also get 503 too_many_connections (the server's connection cap), 431 (a
    header over 16 KiB), 413 (a body over the limit), 408 (a request too slow to arrive) or, for
    a GET without format=, 406 not_acceptable (Accept excludes every media type the route serves;
    field Accept; writes answer in JSON whatever Accept says).
    Every GET route also answers HEAD: the same status and headers, no body. A version and a
    trajectory carry an ETag; If-None-Match with it gives 304 (for a trajectory, before any
    rollout); Cache-Control is no-cache, and Vary: Accept when Accept chose the format.
servers:
  - url: http://127.0.0.1:8080
components:
  securitySchemes:
    bearer: {type: http, scheme: bearer}
  parameters:
    lib: {name: lib, in: path, required: true, schema: {$ref: "#/components/schemas/Name"}, example: lab}
    skill: {name: skill, in: path, required: true, schema: {$ref: "#/components/schemas/Name"}, example: pick-and-place}
    alias: {name: alias, in: path, required: true, schema: {$ref: "#/components/schemas/Name"}, example: stable}
    demo_id: {name: id, in: path, required: true, schema: {type: integer, minimum: 1}, example: 1}
    limit: {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}, description: "At most this many (paging)."}
  headers:
    ETag: {description: "A strong entity tag of the reply's bytes (a trajectory's from the build, the skill's digest, the format and the query; a version's from its document).", schema: {type: string}}
    CacheControl: {description: "no-cache: store and revalidate with the ETag (a library deleted and learned again reuses version numbers, so nothing is immutable).", schema: {type: string}}
  responses:
    NotModified:
      description: If-None-Match names the current ETag; no body.
      headers:
        ETag: {$ref: "#/components/headers/ETag"}
        Cache-Control: {$ref: "#/components/headers/CacheControl"}
    Error:
      description: An error, with the field at fault when there is one.
      content:
        application/problem+json: {schema: {$ref: "#/components/schemas/Error"}}
    TooMany:
      description: |
        Too many uploads at once (too_many_uploads) or too many jobs waiting (too_many_jobs);
        Retry-After says when to try again.
      headers: {Retry-After: {schema: {type: integer}}}
      content:
        application/problem+json: {schema: {$ref: "#/components/schemas/Error"}}
  schemas:
    Token:
      type: object
      required: [id, name, scope, created_at, revoked_at]
      properties:
        id: {type: string, pattern: "^[0-9a-f]{12}$"}
        name: {type: string}
        scope: {enum: [read, write, admin]}
        created_at: {type: string}
        revoked_at: {type: [string, "null"]}
    TokenIssued:
      allOf:
        - {$ref: "#/components/schemas/Token"}
        - type: object
          required: [token]
          properties:
            token: {type: string, pattern: "^mimic_[0-9a-f]{12}_[0-9a-f]{64}$", description: "Authorization: Bearer <token>. Shown once."}
    Name:
      type: string
      pattern: "^[A-Za-z0-9_-][A-Za-z0-9._-]{0,63}$"
    Error:
      description: An RFC 9457 problem document, with code and field as extensions.
      type: object
      additionalProperties: false
      required: [type, title, status, detail, code, field]
      properties:
        type: {type: string, description: "urn:mimic:problem:<code>: names the problem (not a page to fetch)."}
        title: {type: string, description: "The HTTP status' reason phrase."}
        status: {type: integer}
        detail: {type: string, description: "What went wrong, for a person."}
        code: {type: string, description: "Stable, machine-readable: invalid_parameter, not_found, conflict, unauthorized, too_large, unsupported_format, ..."}
        field: {type: [string, "null"], description: "The parameter, header or JSON path at fault."}
    JobError:
      type: [object, "null"]
      properties:
        code: {type: string}
        message: {type: string}
        field: {type: [string, "null"]}
        report: {type: object, description: "For a recording without a usable hand: the quality report of what was found."}
    Status: {enum: [queued, running, done, failed]}
    TurnStats:
      type: object
      properties: {median: {type: number}, max: {type: number}}
    Demo:
      type: object
      additionalProperties: false
      required: [id, name, status, format, recording, progress, report, error, content_kind, created_at, updated_at, links]
      properties:
        id: {type: integer}
        name: {type: string}
        status: {$ref: "#/components/schemas/Status"}
        format: {type: string, description: "csv, json (a hand_track or demonstration document) archive (RGB-D frames: zip, tar, tar.gz, tar.xz, tar.zst) or bag (RealSense)"}
        recording:
          type: object
          required: [sha256]
          properties: {sha256: {type: string, pattern: "^[0-9a-f]{64}$"}}
        progress:
          type: object
          required: [frames_done, frames_total]
          properties: {frames_done: {type: integer}, frames_total: {type: integer}}
        report:
          type: [object, "null"]
          description: Quality report of the extraction (frames total, frames with a hand, duration, ...; docs/hand-3d.md).
          properties:
            source: {type: string}
            frames_total: {type: integer}
            frames_with_hand: {type: integer}
            duration: {type: number}
            jitter_mm:
              type: object
              description: RMS second difference of the wrist over the same triples of kept frames, before and after the mean filter.
              properties: {raw: {type: number}, filtered: {type: number}}
            orientation_jitter_deg:
              type: object
              description: The hand's rotation between consecutive kept frames (degrees), median and largest, over the same pairs before and after the mean filter.
              properties:
                raw: {$ref: "#/components/schemas/TurnStats"}
                filtered: {$ref: "#/components/schemas/TurnStats"}
            orientation_gaps: {type: integer, description: "Kept frames whose hand would have turned faster than max_hand_angular_speed: their orientation was filled in."}
            palm_turned: {type: boolean, description: "The palm frame was turned by pi about the hand's forward axis so that the back of the hand faces away from where the fingers bend (a left hand, or one MediaPipe labelled as its mirror image)."}
        error: {$ref: "#/components/schemas/JobError"}
        content_kind: {enum: [demonstration, hand_track, null]}
        created_at: {type: string}
        updated_at: {type: string}
        links:
          type: object
          properties: {self: {type: string}, track: {type: string}}
    Job:
      type: object
      additionalProperties: false
      required: [id, kind, state, demo, learn, params, result_version, next_job, error, attempts, lease, created_at, updated_at, links]
      properties:
        id: {type: integer}
        kind: {enum: [extract, learn]}
        state: {$ref: "#/components/schemas/Status"}
        demo: {type: integer}
        learn:
          type: [object, "null"]
          properties: {library: {type: string}, skill: {type: string}}
        params: {oneOf: [{$ref: "learn_params.schema.json"}, {type: "null"}]}
        result_version: {type: [integer, "null"], description: "The version a learn job produced (or found identical)."}
        next_job: {type: [integer, "null"], description: "The learn job a finished extraction queued (upload with learn=)."}
        error: {$ref: "#/components/schemas/JobError"}
        attempts: {type: integer}
        lease:
          type: [object, "null"]
          description: "A running job's lease: the instance that holds it (host:pid:random) and until when; null otherwise."
          required: [owner, until]
          properties: {owner: {type: string}, until: {type: [string, "null"]}}
        created_at: {type: string}
        updated_at: {type: string}
        links: {type: object}
        demos: {type: array, items: {type: integer}, description: "A learn job from several demos (docs/promp.md): every one, in order (demo is the first). Absent for one demo."}
        exclude_outliers: {type: boolean, description: "A learn job from several demos: whether the outliers are left out. Absent for one demo."}
    DemoCreated:
      type: object
      additionalProperties: false
      required: [demo, job, recording, reused]
      properties:
        demo: {$ref: "#/components/schemas/Demo"}
        job: {$ref: "#/components/schemas/Job"}
        reused: {type: boolean, description: "The same upload (recording and format, name, learn target) was made before: its demo and extraction job (200), nothing new queued."}
        recording:
          type: object
          required: [sha256, size, already_stored]
          properties:
            sha256: {type: string}
            size: {type: integer}
            already_stored: {type: boolean, description: "The same bytes were uploaded before: stored once."}
    Library:
      type: object
      additionalProperties: false
      required: [name, description, created_at]
      properties:
        name: {$ref: "#/components/schemas/Name"}
        description: {type: string}
        created_at: {type: string}
    Skill:
      type: object
      additionalProperties: false
      required: [library, name, description, created_at, latest_version, version_count, aliases, tags, default_alias]
      properties:
        library: {type: string}
        name: {type: string}
        description: {type: string}
        created_at: {type: string}
        latest_version: {type: [integer, "null"]}
        version_count: {type: integer}
        aliases: {type: object, additionalProperties: {type: integer}}
        tags: {type: object, additionalProperties: {type: string}}
        default_alias: {type: [string, "null"], description: "The alias that trajectory requests without version or alias follow (null: the latest version). Learning a new version then changes nothing a robot receives until the alias moves."}
    Version:
      type: object
      additionalProperties: false
      required: [library, skill, number, demo, demos, params, quality, lineage, digest, created_at, description, tags, archived]
      properties:
        library: {type: string}
        skill: {type: string}
        number: {type: integer, minimum: 1}
        demo: {type: [integer, "null"], description: "The demo it was learned from (null when imported)."}
        demos: {type: array, items: {type: integer}, description: "The local demos it was learned from, in input order (its one demo, or each of several); empty when imported or migrated, whose lineage names the origin store's demos."}
        params: {$ref: "learn_params.schema.json"}
        quality:
          type: object
          properties:
            reproduction_rmse: {type: number, description: "Metres, against the demonstration as given."}
            reproduction_max: {type: number}
            filtered_reproduction_rmse: {type: number, description: "Metres, against the smoothed demonstration the DMP was fit to (when learning smoothed it)."}
            filtered_reproduction_max: {type: number}
            orientation_rmse_deg: {type: number}
            demo_samples: {type: integer}
            tau: {type: number}
            distribution: {$ref: "#/components/schemas/DistributionQuality"}
        lineage:
          type: object
          properties:
            demo_id: {type: integer}
            demo_name: {type: string}
            recording_sha256: {type: string}
            demos:
              type: array
              description: "A version learned from several demos: every one, in order (demo_id etc. above name the first)."
              items:
                type: object
                required: [demo_id, demo_name, recording_sha256]
                properties: {demo_id: {type: integer}, demo_name: {type: string}, recording_sha256: {type: string}}
        archived: {type: boolean, description: "Kept and served by number, but never the latest for an unpinned request, and no alias points at it."}
        digest: {type: string, description: "sha256 of the skill document"}
        created_at: {type: string}
        description: {type: string, description: "What people say of this version (PATCH; the content above never changes)."}
        tags: {type: object, additionalProperties: {type: string}}
        skill_document: {$ref: "skill.schema.json"}
    LearnRequest:
      oneOf:
        - type: object
          additionalProperties: false
          required: [demo]
          properties:
            demo: {type: integer}
            params: {$ref: "learn_params.schema.json"}
        - type: object
          description: "One version from several extracted demos: their distribution (docs/promp.md), learned by a job as one demo's version is."
          additionalProperties: false
          required: [demos]
          properties:
            demos: {type: array, items: {type: integer}, minItems: 2, maxItems: 100}
            params: {$ref: "learn_params.schema.json"}
            exclude_outliers: {type: boolean, default: false, description: "Learn without the demos flagged as outliers (they stay in the quality report)."}
    DistributionQuality:
      type: object
      description: "The quality report of a version learned from several demos (docs/promp.md): metres and radians."
      required: [demos, used, reference, alignment_cost, spread, loo_rmse, loo_max, per_demo]
      properties:
        demos: {type: integer}
        used: {type: integer}
        reference: {type: integer, description: "Index (in demos) of the alignment's reference."}
        alignment_cost: {type: number}
        spread:
          type: object
          properties:
            start: {type: object, properties: {position: {type: number}, orientation: {type: number}}}
            middle: {type: object, properties: {position: {type: number}, orientation: {type: number}}}
            end: {type: object, properties: {position: {type: number}, orientation: {type: number}}}
        loo_rmse: {type: number}
        loo_max: {type: number}
        per_demo:
          type: array
          items:
            type: object
            required: [index, duration, alignment_cost, outlier_distance, outlier, used, loo_rmse, grasp_differs]
            properties:
              index: {type: integer}
              duration: {type: number}
              alignment_cost: {type: number}
              outlier_distance: {type: number, description: "In the other demos' spreads from their mean path; an outlier beyond 3."}
              outlier: {type: boolean}
              used: {type: boolean}
              loo_rmse: {type: number}
              grasp_differs: {type: boolean}
              reason: {type: string}
    TrajectoryRequest:
      type: object
      additionalProperties: false
      required: [start, goal]
      properties:
        start: {$ref: "common.schema.json#/$defs/vec3"}
        goal: {$ref: "common.schema.json#/$defs/vec3"}
        start_orientation: {$ref: "common.schema.json#/$defs/quaternion"}
        goal_orientation: {$ref: "common.schema.json#/$defs/quaternion"}
        start_velocity: {$ref: "common.schema.json#/$defs/vec3", description: "m/s at the start (default at rest)."}
        duration: {type: number}
        tau: {type: number, description: "ROS dmp's name for duration (give one of them)."}
        dt: {type: number}
        goal_tolerance: {type: number}
        continue_past_tau: {type: boolean}
        max_overtime: {type: number}
        start_time: {type: number, description: "Seconds into the movement where the rollout begins, from start (ROS dmp's t_0)."}
        segment: {type: number, description: "Seconds of trajectory from start_time (ROS dmp's seg_length); default to the end."}
    LibraryExport:
      type: object
      required: [kind, schema_version, library, skills]
      properties:
        kind: {const: library_export}
        schema_version: {const: 1}
        library: {$ref: "#/components/schemas/Library"}
        skills:
          type: array
          items:
            type: object
            required: [name, versions, aliases, tags]
            properties:
              name: {type: string}
              description: {type: string}
              created_at: {type: string}
              aliases: {type: object, additionalProperties: {type: integer}}
              tags: {type: object, additionalProperties: {type: string}}
              default_alias: {type: [string, "null"]}
              versions:
                type: array
                items:
                  type: object
                  required: [number, params, params_digest, skill, digest, quality, lineage]
                  properties:
                    number: {type: integer}
                    params: {$ref: "learn_params.schema.json"}
                    params_digest: {type: string}
                    skill: {$ref: "skill.schema.json"}
                    digest: {type: string}
                    quality: {type: object}
                    lineage: {type: object}
                    created_at: {type: string}
                    description: {type: string}
                    tags: {type: object, additionalProperties: {type: string}}
                    distribution:
                      type: object
                      description: "A version learned from several demos (docs/promp.md): the distribution its spread and via-points are served from (the per-demo parameters, the orientation's spread by phase, the grasp timing). Absent for one demo, and in exports made before it was carried: such a version imports and serves its mean only."
                    archived: {type: boolean, default: false}
security:
  - {}
  - bearer: []
tags:
  - {name: operations, description: "Health, readiness, metrics, the build and this document."}
  - {name: demos, description: "Recordings uploaded, their extraction and the tracks found."}
  - {name: jobs, description: "Extraction and learning jobs."}
  - {name: libraries, description: "Skill libraries, their export and import."}
  - {name: skills, description: "Skills of a library."}
  - {name: versions, description: "Immutable skill versions, learned from a demo."}
  - {name: aliases, description: "Named pointers to versions (e.g. stable)."}
  - {name: trajectories, description: "Trajectories for new start and goal poses."}
  - {name: tokens, description: "API tokens with scopes (read, write, admin); an admin token manages them."}
  - {name: web, description: "The web face: the page and its files (docs/web.md)."}
paths:
  /:
    get:
      operationId: getWebPage
      tags: [web]
      summary: The web face (the skill library in the browser; docs/web.md)
      description: "The single page; no token needed (it holds no data and asks for a token when the API wants one). Served with a Content-Security-Policy that allows no inline script."
      responses:
        "200":
          description: index.html
          content: {text/html: {schema: {type: string}, example: "<!doctype html>"}}
        "304": {description: Not modified (If-None-Match).}
  /ui/{file}:
    parameters: [{name: file, in: path, required: true, schema: {type: string}, example: app.js}]
    get:
      operationId: getWebFile
      tags: [web]
      summary: A file of the web face (scripts, the stylesheet, the icon), compiled into mimicd
      responses:
        "200":
          description: The file.
          content:
            text/javascript: {schema: {type: string}}
            text/css: {schema: {type: string}}
            image/svg+xml: {schema: {type: string}}
            text/html: {schema: {type: string}}
        "304": {description: Not modified (If-None-Match).}
        "404": {$ref: "#/components/responses/Error"}
  /healthz:
    get:
      operationId: getHealth
      tags: [operations]
      summary: Liveness
      responses:
        "200":
          description: The process answers.
          content: {application/json: {schema: {type: object, required: [status], properties: {status: {const: ok}}}, example: {status: ok}}}
  /readyz:
    get:
      operationId: getReadiness
      tags: [operations]
      summary: Readiness (the database answers, not shutting down)
      responses:
        "200":
          description: Ready.
          content: {application/json: {schema: {type: object, required: [status], properties: {status: {const: ready}}}, example: {status: ready}}}
        "503": {$ref: "#/components/responses/Error"}
  /metrics:
    get:
      operationId: getMetrics
      tags: [operations]
      summary: Prometheus metrics (requests and latency per route, jobs by state, finished jobs by kind and outcome with their durations, database size, build, process_*)
      responses:
        "200":
          description: Text exposition format.
          content: {text/plain: {schema: {type: string}, example: "mimic_jobs{state=\"queued\"} 0\n"}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/robot:
    get:
      operationId: getRobot
      tags: [trajectories]
      summary: The robot whose limits every trajectory is held to (limits=panda, the default), with every limit
      responses:
        "200":
          description: The robot.
          content:
            application/json:
              schema: {$ref: "robot.schema.json"}
              example: {"cartesian": {"rotation": {"acceleration": 25.0, "jerk": 12500.0, "velocity": 2.5}, "translation": {"acceleration": 13.0, "jerk": 6500.0, "velocity": 1.7}}, "control_period": 0.001, "joint_names": ["panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5", "panda_joint6", "panda_joint7"], "joints": {"acceleration": [15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0], "jerk": [7500.0, 3750.0, 5000.0, 6250.0, 7500.0, 10000.0, 10000.0], "lower": [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973], "torque": [87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0], "torque_rate": [1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0, 1000.0], "upper": [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973], "velocity": [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]}, "kind": "robot", "name": "panda", "planning": {"joint_position_margin": 0.05, "limit_fraction": 0.98}, "schema_version": 1}
        "401": {$ref: "#/components/responses/Error"}
  /v1/version:
    get:
      operationId: getBuildVersion
      tags: [operations]
      summary: The running build (as mimicd --version and the mimic_build_info metric)
      responses:
        "200":
          description: The build.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [name, version, build_type, compiler, skill_schema_version]
                properties:
                  name: {const: mimicd}
                  version: {type: string, description: "The release, e.g. 0.1.0."}
                  build_type: {type: string, description: "CMake's build type (Release, Debug, ...)."}
                  compiler: {type: string}
                  skill_schema_version: {type: integer, description: "The schema_version of the skill documents it writes and reads."}
              example: {name: mimicd, version: 0.1.0, build_type: Release, compiler: GNU 12.2.0, skill_schema_version: 1}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/openapi.json:
    get:
      operationId: getOpenApi
      tags: [operations]
      summary: This document, with the JSON Schemas bundled
      responses:
        "200":
          description: OpenAPI 3.1.
          content: {application/json: {schema: {type: object}, example: {openapi: 3.1.0, info: {title: Mimic API, version: "1"}, paths: {}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/demos:
    post:
      operationId: uploadDemo
      tags: [demos]
      summary: Upload a recording (streamed to disk; stored once per content)
      description: |
        The body is the recording: a trajectory CSV (`t,x,y,z[,qw,qx,qy,qz][,grip]`, text/csv), a
        hand_track / demonstration JSON document (application/json), or an archive of RGB-D frames
        (Open3D or TUM layout, optional mimic.json; application/zip, application/x-tar,
        application/gzip, application/x-xz, application/zstd, or ?format=archive) or a RealSense
        .bag (application/x-rosbag or ?format=bag), from which MediaPipe Hands extracts a hand
        track. Extraction runs as a job. The body comes with a Content-Length or chunked
        (Transfer-Encoding: chunked; the upload limit then holds as it streams).
        With `learn=LIBRARY/SKILL` a new skill version is learned when extraction succeeds; any
        learning parameter (schema learn_params) may then be given as a query parameter.
      parameters:
        - {name: format, in: query, schema: {enum: [csv, json, archive, bag]}, description: "Overrides the Content-Type."}
        - {name: name, in: query, schema: {type: string, maxLength: 200}}
        - {name: learn, in: query, schema: {type: string, pattern: "^[^/]+/[^/]+$"}}
        - {name: reuse, in: query, schema: {type: boolean, default: true}, description: "false: a new demo even when the same upload (recording, name, learn target and parameters) made one that has not failed."}
      requestBody:
        required: true
        content:
          text/csv:
            schema: {type: string}
            example: "t,x,y,z,grip\n0,0.40,0.00,0.20,0\n1,0.45,0.10,0.15,1\n2,0.50,0.20,0.20,1\n"
          application/json: {schema: {type: object}}
          application/zip: {schema: {type: string, format: binary}}
          application/x-tar: {schema: {type: string, format: binary}}
          application/gzip: {schema: {type: string, format: binary, description: "A .tar.gz (also application/x-gzip)."}}
          application/x-gzip: {schema: {type: string, format: binary}}
          application/x-xz: {schema: {type: string, format: binary, description: "A .tar.xz."}}
          application/zstd: {schema: {type: string, format: binary, description: "A .tar.zst (also application/x-zstd)."}}
          application/x-zstd: {schema: {type: string, format: binary}}
          application/x-rosbag: {schema: {type: string, format: binary, description: "A RealSense .bag (also application/x-bag)."}}
          application/x-bag: {schema: {type: string, format: binary}}
          application/octet-stream: {schema: {type: string, format: binary, description: "Only with ?format=: the bytes alone do not say what the recording is."}}
      responses:
        "200":
          description: The same upload was made before (reused true); its demo and extraction job.
          headers: {Location: {schema: {type: string}}}
          content: {application/json: {schema: {$ref: "#/components/schemas/DemoCreated"}}}
        "202":
          description: Stored; extraction queued.
          headers: {Location: {schema: {type: string}}}
          content: {application/json: {schema: {$ref: "#/components/schemas/DemoCreated"}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "411": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "408": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "429": {$ref: "#/components/responses/TooMany"}
        "507": {$ref: "#/components/responses/Error"}
    get:
      operationId: listDemos
      tags: [demos]
      summary: List demos
      parameters:
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}, example: 20}
        - {name: after, in: query, schema: {type: integer, minimum: 0}, description: "Return demos with a larger id (paging).", example: 40}
      responses:
        "200":
          description: Demos by id.
          content:
            application/json:
              schema:
                type: object
                required: [demos, next_after]
                properties:
                  demos: {type: array, items: {$ref: "#/components/schemas/Demo"}}
                  next_after: {type: [integer, "null"]}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/demos/{id}:
    parameters: [{$ref: "#/components/parameters/demo_id"}]
    get:
      operationId: getDemo
      tags: [demos]
      summary: A demo, with its status, progress, quality report and error
      responses:
        "200": {description: The demo., content: {application/json: {schema: {$ref: "#/components/schemas/Demo"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      operationId: deleteDemo
      tags: [demos]
      summary: Delete a demo (refused while a skill version depends on it)
      responses:
        "204": {description: Deleted.}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/demos/{id}/track:
    parameters: [{$ref: "#/components/parameters/demo_id"}]
    get:
      operationId: getDemoTrack
      tags: [demos]
      summary: The extracted track (a demonstration or a hand track), as JSON, CSV or the paper's Fig. 4 (SVG)
      parameters:
        - {name: format, in: query, schema: {enum: [json, csv, svg]}, description: "Or the Accept header. svg: a hand track's yaw, pitch and roll raw against mean-filtered, its rotation between frames (median and largest, raw and filtered), its grasp measure (the hand's opening, or the thumb-index distance) with the grasp thresholds, and the grasp flag (the paper's Fig. 4; 400 for a trajectory demo)."}
        - {name: filter_window, in: query, schema: {type: integer, minimum: 1, maximum: 301}, description: "With format=svg: the mean filter's window in frames; default a third of a second of the track's frames, as learning uses."}
      responses:
        "200":
          description: The track.
          content:
            application/json: {schema: {oneOf: [{$ref: "demonstration.schema.json"}, {$ref: "hand_track.schema.json"}]}}
            text/csv:
              schema:
                type: string
                description: >-
                  A hand track: one row per frame with columns t, valid, interpolated, gap, x, y, z,
                  qw, qx, qy, qz, yaw, pitch, roll, thumb_index, grasp, landmarks_agreed, hand_scale,
                  then l0_x, l0_y, l0_z ... l20_z (the 21 3D landmarks, empty on gaps). A demonstration:
                  t, x, y, z, qw, qx, qy, qz, grip.
            image/svg+xml: {schema: {type: string}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "406": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/demos/{id}/frames/{n}:
    parameters:
      - {$ref: "#/components/parameters/demo_id"}
      - {name: n, in: path, required: true, schema: {type: integer, minimum: 0}, example: 10, description: "The frame's index in the recording, from 0."}
    get:
      operationId: getDemoFrame
      tags: [demos]
      summary: A frame of a recording with the demo's hand drawn on it (JPEG), or where that hand lies in it (JSON)
      description: >-
        The colour frame, scaled to `width`, with the 21 landmarks of the demo's track at the frame's
        time projected through the recording's camera (the 3D hand that was learned from, not a new
        detection); filled-in samples are drawn grey, and a caption gives the frame, its time and
        any gap. The first request for a recording decodes all its frames once (a cache in the data
        folder); later ones take milliseconds. format=json gives the same facts as numbers.
      parameters:
        - {name: width, in: query, schema: {type: integer, minimum: 16, maximum: 640, default: 320}, description: "The picture's width in pixels (its aspect kept)."}
        - {name: landmarks, in: query, schema: {type: boolean, default: true}, description: "false: the frame alone."}
        - {name: format, in: query, schema: {enum: [jpeg, json], default: jpeg}}
      responses:
        "200":
          description: The frame.
          headers:
            X-Landmarks-Drawn: {schema: {enum: ["true", "false"]}, description: "Whether a hand was drawn (JPEG)."}
          content:
            image/jpeg: {schema: {type: string, format: binary}}
            application/json:
              schema:
                type: object
                required: [frame, t, width, height, sample, landmarks]
                properties:
                  frame: {type: integer, minimum: 0}
                  t: {type: number, description: "Seconds since the first frame."}
                  width: {type: integer, description: "Of the recording's colour images."}
                  height: {type: integer}
                  sample:
                    description: "The track's sample at this frame's time; null when the track was trimmed there."
                    oneOf:
                      - {type: "null"}
                      - {type: object, required: [t, valid, interpolated, gap], properties: {t: {type: number}, valid: {type: boolean}, interpolated: {type: boolean}, gap: {type: string}}}
                  landmarks:
                    description: "The 21 landmarks' pixels (x right, y down; pixel centres at i + 0.5) in the recording's image; null on a gap."
                    oneOf:
                      - {type: "null"}
                      - {type: array, minItems: 21, maxItems: 21, items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "406": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/jobs:
    get:
      operationId: listJobs
      tags: [jobs]
      summary: List jobs (extract and learn), oldest first, filtered and paged
      parameters:
        - {name: state, in: query, schema: {$ref: "#/components/schemas/Status"}, example: running}
        - {name: kind, in: query, schema: {enum: [extract, learn]}}
        - {name: demo, in: query, schema: {type: integer, minimum: 1}, description: "The jobs of one demo."}
        - {name: limit, in: query, schema: {type: integer, minimum: 1, maximum: 1000, default: 100}}
        - {name: after, in: query, schema: {type: integer, minimum: 0}, description: "Return jobs with a larger id (paging)."}
      responses:
        "200":
          description: Jobs by id.
          content:
            application/json:
              schema:
                type: object
                required: [jobs, next_after]
                properties:
                  jobs: {type: array, items: {$ref: "#/components/schemas/Job"}}
                  next_after: {type: [integer, "null"], description: "The last id of a full page, for after=; null on the last page."}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/jobs/{id}:
    parameters: [{name: id, in: path, required: true, schema: {type: integer, minimum: 1}, example: 2}]
    get:
      operationId: getJob
      tags: [jobs]
      summary: A job (extract or learn)
      responses:
        "200": {description: The job., content: {application/json: {schema: {$ref: "#/components/schemas/Job"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      operationId: cancelJob
      tags: [jobs]
      summary: Cancel a queued job (it ends failed with error code cancelled; for an extraction its demo too)
      responses:
        "200": {description: The cancelled job., content: {application/json: {schema: {$ref: "#/components/schemas/Job"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/libraries:
    post:
      operationId: createLibrary
      tags: [libraries]
      summary: Create a library
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [name]
              properties: {name: {$ref: "#/components/schemas/Name"}, description: {type: string}}
            example: {name: lab, description: "Pick and place"}
      responses:
        "201": {description: Created., content: {application/json: {schema: {$ref: "#/components/schemas/Library"}, example: {name: lab, description: "Pick and place", created_at: "2026-12-18T09:00:00Z"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
    get:
      operationId: listLibraries
      tags: [libraries]
      summary: List libraries by name, filtered and paged
      parameters:
        - {name: prefix, in: query, schema: {type: string}, description: "Only names that start with it.", example: la}
        - {$ref: "#/components/parameters/limit"}
        - {name: after, in: query, schema: {type: string}, description: "Return names after this one (paging: next_after)."}
      responses:
        "200":
          description: Libraries by name.
          content:
            application/json:
              schema: {type: object, required: [libraries, next_after], properties: {libraries: {type: array, items: {$ref: "#/components/schemas/Library"}}, next_after: {type: [string, "null"], description: "The last name of a full page, for after=; null on the last page."}}}
              example: {libraries: [{name: lab, description: "Pick and place", created_at: "2026-12-18T09:00:00Z"}], next_after: null}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
  /v1/libraries/import:
    post:
      operationId: importLibrary
      tags: [libraries]
      summary: Import a library from an export document (every digest is checked)
      requestBody:
        required: true
        content: {application/json: {schema: {$ref: "#/components/schemas/LibraryExport"}}}
      responses:
        "201": {description: Imported., content: {application/json: {schema: {$ref: "#/components/schemas/Library"}, example: {name: lab, description: "Pick and place", created_at: "2026-12-18T09:00:00Z"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "413": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}:
    parameters: [{$ref: "#/components/parameters/lib"}]
    get:
      operationId: getLibrary
      tags: [libraries]
      summary: A library and its skills
      responses:
        "200":
          description: The library.
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [name, description, created_at, skills]
                properties:
                  name: {$ref: "#/components/schemas/Name"}
                  description: {type: string}
                  created_at: {type: string}
                  skills: {type: array, items: {$ref: "#/components/schemas/Skill"}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      operationId: deleteLibrary
      tags: [libraries]
      summary: Delete a library with all its skills, versions, aliases and tags
      responses:
        "204": {description: Deleted.}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/export:
    parameters: [{$ref: "#/components/parameters/lib"}]
    get:
      operationId: exportLibrary
      tags: [libraries]
      summary: Export a library as one JSON document (every skill, version, alias and tag)
      responses:
        "200": {description: The export., content: {application/json: {schema: {$ref: "#/components/schemas/LibraryExport"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills:
    parameters: [{$ref: "#/components/parameters/lib"}]
    get:
      operationId: listSkills
      tags: [skills]
      summary: Skills of a library by name, filtered by a tag and paged
      parameters:
        - {name: tag, in: query, schema: {type: string}, description: "KEY:VALUE: only skills with this tag.", example: "robot:panda"}
        - {$ref: "#/components/parameters/limit"}
        - {name: after, in: query, schema: {type: string}, description: "Return names after this one (paging: next_after)."}
      responses:
        "200":
          description: Skills by name.
          content:
            application/json:
              schema: {type: object, required: [skills, next_after], properties: {skills: {type: array, items: {$ref: "#/components/schemas/Skill"}}, next_after: {type: [string, "null"]}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}:
    parameters: [{$ref: "#/components/parameters/lib"}, {$ref: "#/components/parameters/skill"}]
    get:
      operationId: getSkill
      tags: [skills]
      summary: A skill (latest version, aliases, tags)
      responses:
        "200": {description: The skill., content: {application/json: {schema: {$ref: "#/components/schemas/Skill"}}}}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    delete:
      operationId: deleteSkill
      tags: [skills]
      summary: Delete a skill with its versions, aliases and tags (refused while a job is learning it; its numbers may be learned again)
      responses:
        "204": {description: Deleted.}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
    patch:
      operationId: updateSkill
      tags: [skills]
      summary: Change a skill's description, tags (replaced as a whole) or default alias
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                description: {type: string}
                tags: {type: object, additionalProperties: {type: string}}
                default_alias: {type: [string, "null"], description: "An existing alias (422 unknown_alias otherwise), or null for none."}
            example: {default_alias: stable}
      responses:
        "200": {description: The skill., content: {application/json: {schema: {$ref: "#/components/schemas/Skill"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/versions:
    parameters: [{$ref: "#/components/parameters/lib"}, {$ref: "#/components/parameters/skill"}]
    post:
      operationId: learnVersion
      tags: [versions]
      summary: Learn a new version from a demo, or from several (demos; identical input returns the existing version)
      requestBody:
        required: true
        content: {application/json: {schema: {$ref: "#/components/schemas/LearnRequest"}}}
      responses:
        "200":
          description: An identical version exists.
          content:
            application/json:
              schema: {type: object, required: [version, job], properties: {version: {$ref: "#/components/schemas/Version"}, job: {type: "null"}}}
        "202":
          description: Learning queued (from one demo or several); poll the job.
          headers: {Location: {schema: {type: string}}}
          content:
            application/json:
              schema: {type: object, required: [version, job], properties: {version: {type: "null"}, job: {$ref: "#/components/schemas/Job"}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
        "429": {$ref: "#/components/responses/TooMany"}
    get:
      operationId: listVersions
      tags: [versions]
      summary: Versions of a skill, oldest first, paged
      parameters:
        - {$ref: "#/components/parameters/limit"}
        - {name: after, in: query, schema: {type: integer, minimum: 0}, description: "Return versions with a larger number (paging: next_after)."}
      responses:
        "200":
          description: Versions.
          content:
            application/json:
              schema: {type: object, required: [versions, next_after], properties: {versions: {type: array, items: {$ref: "#/components/schemas/Version"}}, next_after: {type: [integer, "null"]}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/versions/{n}:
    parameters:
      - {$ref: "#/components/parameters/lib"}
      - {$ref: "#/components/parameters/skill"}
      - {name: n, in: path, required: true, schema: {type: integer, minimum: 1}, example: 3}
    get:
      operationId: getVersion
      tags: [versions]
      summary: One version (params, quality, lineage, digest; the skill document with include_skill=true)
      parameters:
        - {name: include_skill, in: query, schema: {type: boolean}}
      responses:
        "200":
          description: The version.
          headers:
            ETag: {$ref: "#/components/headers/ETag"}
            Cache-Control: {$ref: "#/components/headers/CacheControl"}
          content: {application/json: {schema: {$ref: "#/components/schemas/Version"}}}
        "304": {$ref: "#/components/responses/NotModified"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    patch:
      operationId: updateVersion
      tags: [versions]
      summary: Change a version's description or tags (replaced as a whole), or archive it; its content is immutable
      description: |
        An archived version is kept, and served when asked for by number (version=N), but an
        unpinned request never gets it as the latest, and no alias may point at it: archiving a
        version an alias points at is a 409 (move or delete the alias first), as is setting an
        alias to an archived version. archived false restores it.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              additionalProperties: false
              properties:
                description: {type: string}
                tags: {type: object, additionalProperties: {type: string}}
                archived: {type: boolean}
            example: {description: "passed the bin test on cell 3", tags: {validated: "2026-12-18"}}
      responses:
        "200": {description: The version., content: {application/json: {schema: {$ref: "#/components/schemas/Version"}}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "415": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/versions/{n}/aligned_demos:
    parameters:
      - {$ref: "#/components/parameters/lib"}
      - {$ref: "#/components/parameters/skill"}
      - {name: n, in: path, required: true, schema: {type: integer, minimum: 1}, example: 2}
    get:
      operationId: getAlignedDemos
      tags: [versions]
      summary: The demos a version learned from several was learned from, aligned in time on one clock
      description: |
        Each demo of the version's lineage as learning aligned it, kept with the version's
        distribution when it was learned (prepared as learning prepared it, warped onto the learned
        clock by dynamic time warping on position, orientation and grasp; docs/promp.md#time-alignment):
        every input, an outlier left out by exclude_outliers too (warped onto the learned reference),
        in its own frame (not sent to a request's start and goal). What the web face's explorer
        draws behind the served band. Exported and imported with the distribution. A version
        learned from one demo, or imported from an export made before aligned demos were kept, is a
        422 no_distribution naming version.
      responses:
        "200":
          description: The aligned demos.
          headers:
            ETag: {$ref: "#/components/headers/ETag"}
            Cache-Control: {$ref: "#/components/headers/CacheControl"}
          content:
            application/json:
              schema:
                type: object
                additionalProperties: false
                required: [version, reference, t, demos]
                properties:
                  version: {type: integer}
                  reference: {type: integer, description: "Index (in the lineage's demos) of the alignment's reference: the learned demo of median duration."}
                  t: {type: array, items: {type: number}, description: "The learned clock, seconds from 0: the learned demos' mean pace."}
                  demos:
                    type: array
                    items:
                      type: object
                      additionalProperties: false
                      required: [index, demo_id, used, outlier, position, grip, alignment_cost]
                      properties:
                        index: {type: integer}
                        demo_id: {type: [integer, "null"], description: "The local demo; null for a version imported or migrated from another store (its lineage's ids name that store's demos)."}
                        used: {type: boolean, description: "Learned from (false: left out by exclude_outliers)."}
                        outlier: {type: boolean}
                        position: {type: array, items: {type: array, items: {type: number}, minItems: 3, maxItems: 3}, description: "Metres, base frame, one per sample of t."}
                        grip: {type: array, items: {type: number}, description: "1 closed, 0 open, one per sample of t."}
                        alignment_cost: {type: number, description: "Metres: the mean pair cost of its warp onto the reference (0 for the reference)."}
        "304": {$ref: "#/components/responses/NotModified"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/aliases/{alias}:
    parameters: [{$ref: "#/components/parameters/lib"}, {$ref: "#/components/parameters/skill"}, {$ref: "#/components/parameters/alias"}]
    get:
      operationId: getAlias
      tags: [aliases]
      summary: The version an alias points at
      responses:
        "200":
          description: The alias.
          content:
            application/json:
              schema: {type: object, required: [alias, version], properties: {alias: {type: string}, version: {type: integer}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
    put:
      operationId: setAlias
      tags: [aliases]
      summary: Point an alias (e.g. stable) at a version
      requestBody:
        required: true
        content:
          application/json:
            schema: {type: object, required: [version], properties: {version: {type: integer, minimum: 1}}}
      responses:
        "200":
          description: The alias.
          content:
            application/json:
              schema: {type: object, required: [alias, version], properties: {alias: {type: string}, version: {type: integer}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
    delete:
      operationId: deleteAlias
      tags: [aliases]
      summary: Remove an alias (409 while it is the skill's default alias)
      responses:
        "204": {description: Removed.}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/trajectory:
    parameters: [{$ref: "#/components/parameters/lib"}, {$ref: "#/components/parameters/skill"}]
    get:
      operationId: getTrajectory
      tags: [trajectories]
      summary: A trajectory for a new start and goal (the version or alias given, else the skill's default alias, else the latest version; X-Mimic-Skill-Version says which)
      parameters:
        - {name: start, in: query, required: true, schema: {type: string}, description: "x,y,z"}
        - {name: goal, in: query, required: true, schema: {type: string}, description: "x,y,z"}
        - {name: version, in: query, schema: {type: integer, minimum: 1}}
        - {name: alias, in: query, schema: {$ref: "#/components/schemas/Name"}}
        - {name: start_orientation, in: query, schema: {type: string}, description: "w,x,y,z"}
        - {name: goal_orientation, in: query, schema: {type: string}, description: "w,x,y,z (skills learned with orientation=dmp or euler)"}
        - {name: start_velocity, in: query, schema: {type: string}, description: "vx,vy,vz in m/s (at most 10 in all; default at rest): replanning from a moving state, as ROS dmp's x_dot_0."}
        - {name: duration, in: query, schema: {type: number, minimum: 0.01, maximum: 3600}, description: "tau; default the demo's"}
        - {name: tau, in: query, schema: {type: number, minimum: 0.01, maximum: 3600}, description: "ROS dmp's name for duration (give one of them)."}
        - {name: dt, in: query, schema: {type: number, minimum: 0.0001, maximum: 10, default: 0.01}}
        - {name: goal_tolerance, in: query, description: "Metres: at tau the rollout stops if this close to the goal, else it settles (max_overtime). The distance left is in goal_distance (JSON) and the X-Mimic-Goal-Distance header.", schema: {type: number, minimum: 0.000001, maximum: 1, default: 0.001}}
        - {name: continue_past_tau, in: query, schema: {type: boolean, default: true}}
        - {name: max_overtime, in: query, description: "Settling past tau, in units of tau.", schema: {type: number, minimum: 0, maximum: 2, default: 0.1}}
        - {name: start_time, in: query, description: "Seconds into the movement where the rollout begins (ROS dmp's t_0): the phase, forcing and gripper schedule start there, from start and start_velocity (the robot's state then); sample times run from it. Below the duration.", schema: {type: number, minimum: 0, maximum: 3600, default: 0}}
        - {name: segment, in: query, description: "Seconds of trajectory from start_time (ROS dmp's seg_length); default to the end.", schema: {type: number, minimum: 0.0001, maximum: 3600}}
        - {name: format, in: query, schema: {enum: [json, csv, msgpack, svg]}, description: "Or the Accept header. svg: the paper's Fig. 5, X, Y, Z, yaw, pitch, roll and gripper over time beside the demonstration the version learned from, and its thumb-index distance (not with space=joint)."}
        - name: precision
          in: query
          schema: {oneOf: [{const: full}, {type: integer, minimum: 0, maximum: 15}], default: 9}
          description: "Decimals of every number in JSON and CSV (trailing zeros dropped); 9 resolves a nanometre. full: the shortest form that reads back to the same double."
        - name: limits
          in: query
          schema: {enum: [panda, none], default: panda}
          description: "panda: the trajectory is within the Panda's limits (joint position, velocity, acceleration, jerk, torque, torque rate; the tool's Cartesian velocity, acceleration and jerk; reach along the path), time-scaled where the duration asked for would break one, and the reply says how (time_scaling, feasibility). none: the raw DMP rollout, unchecked (robots Mimic does not describe). docs/robot.md."
        - {name: time_scaling, in: query, schema: {enum: ["on", "off"], default: "on"}, description: "off: a trajectory past a rate limit is not slowed but refused, 422 limit_exceeded naming the limit, its peak and the factor that would fit."}
        - {name: spread, in: query, schema: {enum: ["0", "1", "true", "false"], default: "0"}, description: "1: per-sample standard deviations beside the samples (JSON position_std and orientation_std; CSV columns sx,sy,sz,srx,sry,srz). Only for a version learned from several demos (else 422 naming spread); not with space=joint."}
        - {name: via, in: query, schema: {type: string}, description: "t,x,y,z[,sigma] (seconds, metres; sigma default 0: exact), several separated by ';' (at most 20): the most likely trajectory of the distribution through them (docs/promp.md); with spread=1 the band is the conditioned distribution's (narrow at the points, the named start and goal). Only for a version learned from several demos (else 422 naming via)."}
        - {name: obstacles, in: query, schema: {type: string}, description: "A JSON array of obstacles (obstacles.schema.json), URL-encoded: spheres, boxes and vertical cylinders in the base frame, each with its margin. Where the plain DMP path does not keep a margin it is led over or around them, by a smooth detour or a steering coupling term (docs/obstacles.md); the reply's obstacles member reports each one's clearance. A path that keeps no margin is a 422 obstacle_not_cleared naming the obstacle (field obstacles[i]) and the time of closest approach."}
        - {name: obstacles_policy, in: query, schema: {enum: [strict, best_effort], default: strict}, description: "best_effort: a path that keeps no margin is served (the best found), its obstacles.clear false."}
        - {name: held_size, in: query, schema: {type: string, default: "0.09,0.06,0.04"}, description: "sx,sy,sz in metres: the object the gripper holds while closed (x the fingers, y between the pads, z the approach), boxed wherever a grasp can hold it (docs/obstacles.md#held-object), which must clear the obstacles too; default the paper's sponge. none: nothing held."}
        - {name: space, in: query, schema: {enum: [cartesian, joint], default: cartesian}, description: "joint: the arm's joint positions, velocities and accelerations along the trajectory, shaped as a ROS JointTrajectory (joint_trajectory.schema.json; json, csv or msgpack); 422 unreachable naming the first time out of reach."}
      responses:
        "200":
          description: The trajectory.
          headers:
            X-Mimic-Skill-Version: {schema: {type: integer}}
            X-Mimic-Skill-Digest: {schema: {type: string}}
            X-Mimic-Goal-Distance: {description: "Metres from the last position to the goal.", schema: {type: string}}
            X-Mimic-Time-Scale: {description: "Within the robot's limits: how much slower than asked the trajectory runs (1: as asked).", schema: {type: string}}
            X-Mimic-Binding-Limit: {description: "The limit that set the time scale, when it is above 1.", schema: {type: string}}
            X-Mimic-Within-Limits: {description: "true when the trajectory is within every limit of the robot.", schema: {type: string}}
            X-Mimic-Obstacles-Clear: {description: "With obstacles: true when every margin is kept (false only under obstacles_policy=best_effort).", schema: {type: string}}
            ETag: {$ref: "#/components/headers/ETag"}
            Cache-Control: {$ref: "#/components/headers/CacheControl"}
          content:
            application/json: {schema: {oneOf: [{$ref: "trajectory.schema.json"}, {$ref: "joint_trajectory.schema.json"}]}}
            text/csv: {schema: {type: string}}
            application/msgpack: {schema: {type: string, contentEncoding: binary}}
            image/svg+xml: {schema: {type: string}}
        "304": {$ref: "#/components/responses/NotModified"}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "406": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/libraries/{lib}/skills/{skill}/trajectories:
    parameters: [{$ref: "#/components/parameters/lib"}, {$ref: "#/components/parameters/skill"}]
    post:
      operationId: getTrajectories
      tags: [trajectories]
      summary: Trajectories for a batch of start/goal pairs from one version
      description: At most --max-batch-samples samples in all (1,000,000 by default), counted before any rollout; past it a 422 too_many_samples naming the field requests.
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [requests]
              properties:
                requests: {type: array, minItems: 1, maxItems: 100, items: {$ref: "#/components/schemas/TrajectoryRequest"}}
                version: {type: integer, minimum: 1}
                alias: {type: string}
                precision: {oneOf: [{const: full}, {type: integer, minimum: 0, maximum: 15}], default: 9}
                limits: {enum: [panda, none], default: panda, description: "As the GET route's limits, for every request."}
                time_scaling: {enum: ["on", "off"], default: "on", description: "As the GET route's time_scaling, for every request."}
                obstacles: {$ref: "obstacles.schema.json", description: "As the GET route's obstacles (a JSON array here, not text), for every request."}
                obstacles_policy: {enum: [strict, best_effort], default: strict, description: "As the GET route's, for every request; under strict one request that keeps no margin refuses the batch (422 naming requests[i].obstacles[j])."}
                held_size: {type: string, default: "0.09,0.06,0.04", description: "As the GET route's held_size, for every request."}
      responses:
        "200":
          description: One trajectory per request, in order.
          content:
            application/json:
              schema:
                type: object
                required: [version, digest, trajectories]
                properties:
                  version: {type: integer}
                  digest: {type: string}
                  trajectories: {type: array, items: {$ref: "trajectory.schema.json"}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "422": {$ref: "#/components/responses/Error"}
  /v1/tokens:
    post:
      operationId: createToken
      tags: [tokens]
      summary: Issue a token (its secret is in this reply only; the server keeps its sha256)
      requestBody:
        required: true
        content:
          application/json:
            schema:
              type: object
              required: [name, scope]
              additionalProperties: false
              properties:
                name: {type: string, minLength: 1, maxLength: 200, description: "Who or what holds it."}
                scope: {enum: [read, write, admin]}
            example: {name: robot-3, scope: read}
      responses:
        "201":
          description: Issued.
          headers: {Location: {schema: {type: string}}}
          content: {application/json: {schema: {$ref: "#/components/schemas/TokenIssued"}}}
        "400": {$ref: "#/components/responses/Error"}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
    get:
      operationId: listTokens
      tags: [tokens]
      summary: Every token issued, revoked ones included (no secrets)
      responses:
        "200":
          description: The tokens, oldest first.
          content:
            application/json:
              schema:
                type: object
                required: [tokens]
                properties: {tokens: {type: array, items: {$ref: "#/components/schemas/Token"}}}
              example: {tokens: [{id: 3f9c2a71b0de, name: robot-3, scope: read, created_at: "2026-12-18T08:00:00.000Z", revoked_at: null}]}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
  /v1/tokens/{id}:
    parameters: [{name: id, in: path, required: true, schema: {type: string}, example: 3f9c2a71b0de}]
    delete:
      operationId: revokeToken
      tags: [tokens]
      summary: Revoke a token (at once on this instance, within 5 s on others; revoking again changes nothing)
      responses:
        "204": {description: Revoked.}
        "401": {$ref: "#/components/responses/Error"}
        "403": {$ref: "#/components/responses/Error"}
        "404": {$ref: "#/components/responses/Error"}
        "409": {$ref: "#/components/responses/Error"}
