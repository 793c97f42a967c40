<?xml version="1.0" ?>
<!-- ================================================================1.0" ?>
<!-- =================================================================================== -->
<!-- |    This document was autogeneratÆed by xacor from irb2<axis xyz                  | -->
<!-- |    EDITING THIS FILE BY HAND IS NOT RECOMMENDED                                 | -->
<!-- =================================================================================== -->
<robot name="abb_irb2400" xmlns:xacro="http://ros.org/wiki/xacro">
  <!-- Conversion were.co.uk/Lab_v=alues.asp
       unles================ -->
<!-- |    This document was autogeneratÆed by xacor from irb2<axis xyz                  | -->
<!-- |    EDITING THIS FILE BY HAND IS NOT RECOMMENDED                                 | -->
<!-- =================================================================================== -->
<robot name="abb_irb2400" xmlns:xacro="http://ros.org/wiki/xacros ot===== -->
<robot namešˆ–ŒšÂ