# server/jobs: extraction and learning jobs: the queue's steps on the store, the runner's threads,
# the work itself, and the worker processes it runs in. No HTTP.
add_library(mimic_server_jobs jobs.cpp job_runner.cpp job_work.cpp job_worker.cpp learn_from_demos.cpp)
mimic_export_headers(mimic_server_jobs server/jobs)
target_link_libraries(mimic_server_jobs PUBLIC mimic_server_data mimic_server_metrics mimic_storage mimic_hands
  PRIVATE mimic_extract mimic_features mimic_recording mimic_promp)
mimic_warnings(mimic_server_jobs)
