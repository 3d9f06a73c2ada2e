// Runs a Qt SCXML machine in a QCoreApplication event loop until it finishes (a top-level final
// state), timing from start() to finished().
#pragma once

#include <QCoreApplication>
#include <QScxmlStateMachine>
#include <cstdio>

#include "common.h"

namespace peers {

struct QtRun {
  bool finished = false;
  Clock::duration elapsed{};
};

// `submitted`: set by a program that submits external events from slots (the null datamodel)
// whenever it submits one; null for charts that raise their events to the internal queue.
inline QtRun runQt(QCoreApplication& app, QScxmlStateMachine& sm, bool* submitted = nullptr) {
  QtRun r;
  for (const QScxmlError& e : sm.parseErrors()) {
    std::fprintf(stderr, "%s\n", qPrintable(e.toString()));
  }
  Clock::time_point t0;
  QObject::connect(&sm, &QScxmlStateMachine::finished, &app, [&] {
    r.elapsed = Clock::now() - t0;
    r.finished = true;
    app.quit();
  });
  // Stable (both queues empty) before the end means the machine waits for an event that will
  // not come, for example one that no state took: stop instead of hanging. With internal events
  // only, that is the first stable state; with submitted ones, one reached without a new event.
  QObject::connect(&sm, &QScxmlStateMachine::reachedStableState, &app, [&] {
    if (submitted != nullptr && *submitted) {
      *submitted = false;
    } else {
      app.quit();
    }
  });
  t0 = Clock::now();
  sm.start();
  app.exec();
  return r;
}

}  // namespace peers
