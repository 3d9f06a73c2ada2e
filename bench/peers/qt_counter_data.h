// The C++ datamodel of chart 1 (scxml/counter_cpp.scxml): its members are the chart's data, and
// qscxmlc compiles the chart's conditions and scripts into methods of this class.
#pragma once

#include <QScxmlCppDataModel>

class CounterData : public QScxmlCppDataModel {
  Q_OBJECT
  Q_SCXML_DATAMODEL
 public:
  int max = 0;
  int value = 0;
  long long count = -1;
};
