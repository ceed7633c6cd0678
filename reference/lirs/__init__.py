# SPDX-License-Identifier: Apache-2.0
"""LIRS: rotation-angle measurement of flat workpieces (Cao & Ouyang, Sensors 2019).

Float reference (the accuracy yardstick), bit-exact fixed-point model of the
streaming core (the contract that hls/ and rtl/ implement) and the tools around them.
"""

__version__ = "0.1.0"
