#include "cosim/sumo_messages.h"

#include <gtest/gtest.h>

namespace standoff::cosim {
namespace {

TEST(SumoReason, QuotesTheFirstErrorOfSumosOutputAndCountsTheRest) {
  const std::string output =
      "Loading net-file from 'grid.net.xml' ... done (72ms).\n"
      "Error: The lane nolane_0 to use within the busStop 'bs' is not known.\n"
      "Error: Could not end a stopping place that is not opened.\n";
  EXPECT_EQ(sumoReason(output, "Process Error"),
            "Error: The lane nolane_0 to use within the busStop 'bs' is not known. (and 1 more "
            "SUMO error)");
}

TEST(SumoReason, JoinsTheIndentedLinesThatContinueAnError) {
  const std::string output =
      "Error: unterminated start tag 'vType'\n In file 'broken.add.xml'\n At line/column 2/27.\n"
      "Quitting (on error).\n";
  EXPECT_EQ(sumoReason(output, "Process Error"),
            "Error: unterminated start tag 'vType' In file 'broken.add.xml' At line/column 2/27.");
}

TEST(SumoReason, WithoutErrorLinesTheExceptionTextOnOneLine) {
  EXPECT_EQ(sumoReason("",
                       "The edge 'x' within the route for vehicle 'v1' is not known.\n The "
                       "route can not be build."),
            "Error: The edge 'x' within the route for vehicle 'v1' is not known. The route can "
            "not be build.");
  EXPECT_EQ(sumoReason("Warning: something\n", "Error: already prefixed"),
            "Error: already prefixed");
  EXPECT_EQ(sumoReason("", ""), "Error: (SUMO gave no reason)");
}

TEST(SumoErrorCapture, TakesWhatIsWrittenToCerrAndPassesItOnUnlessDiscarded) {
  std::ostringstream terminal;
  std::streambuf* before = std::cerr.rdbuf(terminal.rdbuf());
  {
    SumoErrorCapture capture;
    std::cerr << "Error: quoted\n";
    EXPECT_EQ(capture.text(), "Error: quoted\n");
    capture.discard();
  }
  EXPECT_EQ(terminal.str(), "");
  {
    SumoErrorCapture capture;
    std::cerr << "Warning: not quoted\n";
  }
  EXPECT_EQ(terminal.str(), "Warning: not quoted\n");
  EXPECT_EQ(std::cerr.rdbuf(terminal.rdbuf()), terminal.rdbuf());
  std::cerr.rdbuf(before);
}

}  // namespace
}  // namespace standoff::cosim
