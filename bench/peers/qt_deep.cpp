// Chart 3, three levels with data flow, in Qt 6 SCXML (scxml/deep_*.scxml, compiled with
// qscxmlc), run in a QCoreApplication event loop:
//   cpp:  C++ datamodel (qt_deep_data.h); Leaf raises Next/MaxReached (internal queue).
//   ecma: ecmascript datamodel (QJSEngine), the same chart.
//   null: null datamodel; slots connected to the states map the values (entered: down, left:
//         up) and Leaf's submits the events (external).
#include "deep_cpp.h"
#include "deep_ecma.h"
#include "deep_null.h"
#include "qt_deep_data.h"
#include "qt_run.h"

int main(int argc, char** argv) {
  peers::Args a = peers::parseArgs(argc, argv, {"cpp", "ecma", "null"});
  QCoreApplication app(argc, argv);
  if (a.mode == 0) {
    DeepData dm;
    dm.max = a.n;
    DeepCpp sm;
    sm.setDataModel(&dm);
    peers::QtRun r = peers::runQt(app, sm);
    return peers::report(a.n, r.finished ? dm.count : -1, r.elapsed);
  }
  if (a.mode == 1) {
    DeepEcma sm;
    sm.setInitialValues({{QStringLiteral("max"), a.n}});
    peers::QtRun r = peers::runQt(app, sm);
    long long count = sm.dataModel()->scxmlProperty(QStringLiteral("count")).toLongLong();
    return peers::report(a.n, r.finished ? count : -1, r.elapsed);
  }
  DeepNull sm;
  DeepData d;  // the chart's values, kept by the slots
  const QString next = QStringLiteral("Next"), last = QStringLiteral("MaxReached");
  bool submitted = false;
  sm.connectToState(QStringLiteral("L1"), &app, [&](bool active) {
    if (active) {
      d.l1in = d.value;
    } else {
      d.value = d.l1out;
    }
  });
  sm.connectToState(QStringLiteral("L2"), &app, [&](bool active) {
    if (active) {
      d.l2in = d.l1in;
    } else {
      d.l1out = d.l2out;
    }
  });
  sm.connectToState(QStringLiteral("Leaf"), &app, [&](bool active) {
    if (!active) {
      d.l2out = d.leafout;
      return;
    }
    d.leafout = d.l2in + 1;
    sm.submitEvent(d.leafout < a.n ? next : last);
    submitted = true;
  });
  sm.connectToState(QStringLiteral("Done"), &app, [&](bool active) {
    if (active) d.count = d.value;
  });
  peers::QtRun r = peers::runQt(app, sm, &submitted);
  return peers::report(a.n, r.finished ? d.count : -1, r.elapsed);
}
