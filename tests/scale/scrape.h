// Test helpers for many daemons: free loopback ports, and reading a Prometheus text page
// over plain HTTP.
#ifndef FOOTHOLD_TESTS_SCALE_SCRAPE_H_
#define FOOTHOLD_TESTS_SCALE_SCRAPE_H_

#include <string>

namespace foothold::testing {

// A TCP port on 127.0.0.1 that was free a moment ago (bound to 0, read, closed).
int FreePort();

// The body of GET http://ADDRESS/metrics (ADDRESS is HOST:PORT); "" when it cannot connect.
std::string Scrape(const std::string& address);

// The value of the sample named exactly `series` (`name{label="v",...}` as Prometheus writes
// it) in a text page; -1 when absent.
double Sample(const std::string& page, const std::string& series);

}  // namespace foothold::testing

#endif  // FOOTHOLD_TESTS_SCALE_SCRAPE_H_
