// The C++ datamodel of chart 3 (scxml/deep_cpp.scxml): its members are the chart's data, and
// qscxmlc compiles the chart's conditions and scripts into methods of this class.
#pragma once

#include <QScxmlCppDataModel>

class DeepData : public QScxmlCppDataModel {
  Q_OBJECT
  Q_SCXML_DATAMODEL
 public:
  int max = 0;
  int value = 0;  // L1's input, and its output after it is left
  int l1in = 0, l1out = 0, l2in = 0, l2out = 0, leafout = 0;
  long long count = -1;
};
