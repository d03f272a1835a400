// Must not compile: the data folder is below the jobs that fill it.
#include "server/jobs/jobs.hpp"
