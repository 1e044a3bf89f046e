<?xml version="1.0"?>
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>HAAR</featureType>
  <height>24</height>
  <width>28</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>0.995</minHitRate>
    <maxFalseAlarm>0.1</maxFalseAlarm>
    <weightTrimRate>0.95</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>200</maxWeakCount>
  </stageParams>
  <featureParams>
    <maxCatCount>0</maxCatCount>
    <featSize>1</featSize>
    <mode>BASIC</mode>
  </featureParams>
  <stageNum>6</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>26</maxWeakCount>
      <stageThreshold>-1.18926013</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.105433829</internalNodes>
          <leafValues>0.559677422 -0.657918155</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.00145193329</internalNodes>
          <leafValues>0.498843074 -0.489628285</leafValues></_>
        <_>
          <internalNodes>0 -1 2 0.00284623774</internalNodes>
          <leafValues>-0.400309563 0.43984741</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.00443706196</internalNodes>
          <leafValues>0.590779543 -0.243558496</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.00662547536</internalNodes>
          <leafValues>0.53806299 -0.239672095</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00376137532</internalNodes>
          <leafValues>0.468339503 -0.240523055</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.00363276666</internalNodes>
          <leafValues>0.392440438 -0.282556295</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.00969104376</internalNodes>
          <leafValues>0.667193353 -0.127236813</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0055867862</internalNodes>
          <leafValues>0.457430422 -0.285810173</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.00819863193</internalNodes>
          <leafValues>0.586516678 -0.188980103</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.00583986845</internalNodes>
          <leafValues>0.554463863 -0.170202702</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.022419747</internalNodes>
          <leafValues>0.517414868 -0.184150591</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.0134416744</internalNodes>
          <leafValues>-0.156750605 0.582066536</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00374296261</internalNodes>
          <leafValues>0.296146035 -0.419310063</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0725542307</internalNodes>
          <leafValues>0.591656566 -0.172537193</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00117670931</internalNodes>
          <leafValues>-0.295671076 0.428343534</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00295460969</internalNodes>
          <leafValues>-0.287738949 0.338577271</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0546289757</internalNodes>
          <leafValues>0.745712757 -0.126741916</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.000998930191</internalNodes>
          <leafValues>-0.746909082 0.143414319</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00186138717</internalNodes>
          <leafValues>-0.690544307 0.114550777</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00129540893</internalNodes>
          <leafValues>0.545276761 -0.155690372</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.0310653728</internalNodes>
          <leafValues>0.528627813 -0.154933259</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.000823051785</internalNodes>
          <leafValues>0.385560423 -0.197436064</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.0157789215</internalNodes>
          <leafValues>-0.075173825 0.825837433</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0541735515</internalNodes>
          <leafValues>0.440855205 -0.180341408</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.0124808457</internalNodes>
          <leafValues>0.357039034 -0.225688562</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>46</maxWeakCount>
      <stageThreshold>-1.11100984</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 26 0.00207354128</internalNodes>
          <leafValues>-0.626500487 0.316618919</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.00291359378</internalNodes>
          <leafValues>-0.329706132 0.413035721</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.00179788936</internalNodes>
          <leafValues>0.261106223 -0.338423461</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00121259596</internalNodes>
          <leafValues>-0.189866334 0.444961548</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00900091324</internalNodes>
          <leafValues>0.192492709 -0.413871527</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00813934952</internalNodes>
          <leafValues>0.334051818 -0.278809696</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.00155765121</internalNodes>
          <leafValues>-0.156537548 0.545244753</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0044010235</internalNodes>
          <leafValues>-0.923104584 0.0871016681</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.00304170093</internalNodes>
          <leafValues>-0.256028593 0.30180645</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00369544234</internalNodes>
          <leafValues>0.490243673 -0.162424177</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.00672847126</internalNodes>
          <leafValues>0.340344131 -0.213072985</leafValues></_>
        <_>
          <internalNodes>0 -1 37 0.00215532212</internalNodes>
          <leafValues>-0.231474459 0.297544718</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.0646026134</internalNodes>
          <leafValues>0.436819464 -0.145300657</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.206640184</internalNodes>
          <leafValues>0.649435878 -0.0983577371</leafValues></_>
        <_>
          <internalNodes>0 -1 40 0.00273978035</internalNodes>
          <leafValues>-0.173344001 0.387257665</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.0441278517</internalNodes>
          <leafValues>0.605608106 -0.10880322</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0251731873</internalNodes>
          <leafValues>0.288177609 -0.275506973</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.00645990763</internalNodes>
          <leafValues>-0.142383069 0.482657939</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.000345398992</internalNodes>
          <leafValues>0.317227691 -0.172096342</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.00458698533</internalNodes>
          <leafValues>0.632064641 -0.103849277</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.0165383294</internalNodes>
          <leafValues>0.419202805 -0.128748119</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0125385933</internalNodes>
          <leafValues>0.242482245 -0.263384074</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.00266255205</internalNodes>
          <leafValues>0.411619037 -0.130753726</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00416981615</internalNodes>
          <leafValues>0.490521729 -0.109882079</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.00149401696</internalNodes>
          <leafValues>0.0879432708 -0.646079183</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.0364722908</internalNodes>
          <leafValues>0.0642302111 -0.682327509</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00229033642</internalNodes>
          <leafValues>0.308713108 -0.16239132</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.00262772874</internalNodes>
          <leafValues>-0.331381053 0.165158421</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.0133130606</internalNodes>
          <leafValues>0.53097403 -0.098233752</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.191940665</internalNodes>
          <leafValues>0.490770131 -0.123958804</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.013805504</internalNodes>
          <leafValues>0.407932252 -0.128481999</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.000424997881</internalNodes>
          <leafValues>-0.239355654 0.23401542</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.00140131894</internalNodes>
          <leafValues>0.556963861 -0.097706452</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.124769941</internalNodes>
          <leafValues>0.697736382 -0.0722312853</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.00096093223</internalNodes>
          <leafValues>-0.77696532 0.0810229555</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.00318212248</internalNodes>
          <leafValues>0.294588745 -0.192090407</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0411447249</internalNodes>
          <leafValues>0.21209994 -0.296992809</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.000945220934</internalNodes>
          <leafValues>0.398617983 -0.157810226</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.018244002</internalNodes>
          <leafValues>-0.116651922 0.402051717</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.00268220995</internalNodes>
          <leafValues>-0.243835822 0.202696651</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.00436659902</internalNodes>
          <leafValues>0.424139202 -0.116371259</leafValues></_>
        <_>
          <internalNodes>0 -1 66 -0.00416578166</internalNodes>
          <leafValues>0.313711792 -0.128530726</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.000816510816</internalNodes>
          <leafValues>0.229455039 -0.215970814</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.00646307133</internalNodes>
          <leafValues>-0.0873657241 0.564389884</leafValues></_>
        <_>
          <internalNodes>0 -1 69 0.207281083</internalNodes>
          <leafValues>-0.0565368272 0.746743858</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00464797439</internalNodes>
          <leafValues>0.322633117 -0.132377595</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>64</maxWeakCount>
      <stageThreshold>-1.02487683</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 71 -0.0961580873</internalNodes>
          <leafValues>0.423255801 -0.588805139</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.00307637407</internalNodes>
          <leafValues>0.462099552 -0.188912183</leafValues></_>
        <_>
          <internalNodes>0 -1 73 0.00227373256</internalNodes>
          <leafValues>-0.252031744 0.234240457</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.0017485295</internalNodes>
          <leafValues>0.433234096 -0.120096378</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.0339422226</internalNodes>
          <leafValues>0.377100408 -0.151268989</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.0174728502</internalNodes>
          <leafValues>-0.0923407525 0.69442296</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.00259179622</internalNodes>
          <leafValues>-0.617756367 0.100810744</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.00838792697</internalNodes>
          <leafValues>0.608472347 -0.0795604661</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.00129942538</internalNodes>
          <leafValues>-0.77933526 0.0714878663</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.00129126105</internalNodes>
          <leafValues>0.288098842 -0.168985084</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.00489438139</internalNodes>
          <leafValues>0.180061966 -0.289627105</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.0135654267</internalNodes>
          <leafValues>-0.0599485412 0.82099396</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.000436513626</internalNodes>
          <leafValues>-0.513009489 0.107841849</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.00165663403</internalNodes>
          <leafValues>0.344540745 -0.139986098</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.00234060409</internalNodes>
          <leafValues>0.166962847 -0.273317993</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.00210875482</internalNodes>
          <leafValues>0.371228516 -0.137076989</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.0305964425</internalNodes>
          <leafValues>-0.158921108 0.329126239</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.085009478</internalNodes>
          <leafValues>0.115176901 -0.4806014</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.00489481911</internalNodes>
          <leafValues>-0.131511495 0.404841751</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.0012631393</internalNodes>
          <leafValues>-0.158127725 0.307431519</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.00292394287</internalNodes>
          <leafValues>-0.104876123 0.413177609</leafValues></_>
        <_>
          <internalNodes>0 -1 92 0.000338066136</internalNodes>
          <leafValues>0.0851375684 -0.573165119</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.00168551877</internalNodes>
          <leafValues>-0.146990269 0.285628766</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00457524881</internalNodes>
          <leafValues>0.520423651 -0.0909626558</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -9.7420314e-05</internalNodes>
          <leafValues>-0.411652476 0.102697782</leafValues></_>
        <_>
          <internalNodes>0 -1 95 0.000116158772</internalNodes>
          <leafValues>0.105786547 -0.368985772</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.0158304349</internalNodes>
          <leafValues>0.284825832 -0.148102254</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.0897108316</internalNodes>
          <leafValues>0.0513175055 -0.902669907</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00629420346</internalNodes>
          <leafValues>0.613342106 -0.0904293358</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.122119933</internalNodes>
          <leafValues>0.284501314 -0.151331455</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.300329685</internalNodes>
          <leafValues>0.062601544 -0.751426041</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.0137141729</internalNodes>
          <leafValues>0.374541491 -0.112817205</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00119390432</internalNodes>
          <leafValues>-0.180456549 0.243611649</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.00385473529</internalNodes>
          <leafValues>-0.117885441 0.32505402</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.0014552424</internalNodes>
          <leafValues>0.270069897 -0.150873154</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.00193376164</internalNodes>
          <leafValues>-0.0871669129 0.486673325</leafValues></_>
        <_>
          <internalNodes>0 -1 106 0.000220161499</internalNodes>
          <leafValues>0.103844017 -0.418960929</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.00859623589</internalNodes>
          <leafValues>0.588434875 -0.0736174509</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.000805570278</internalNodes>
          <leafValues>0.16304864 -0.266595304</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.00156636105</internalNodes>
          <leafValues>0.156215623 -0.238131985</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.00340494351</internalNodes>
          <leafValues>0.4309946 -0.105327532</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.00117262476</internalNodes>
          <leafValues>-0.277187675 0.173890337</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.0180941373</internalNodes>
          <leafValues>-0.0792727619 0.63125366</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.000117643736</internalNodes>
          <leafValues>0.0996075049 -0.446716726</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.0135812759</internalNodes>
          <leafValues>0.285745203 -0.133635029</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00376467174</internalNodes>
          <leafValues>-0.758082986 0.0507497601</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.00245096162</internalNodes>
          <leafValues>0.314344496 -0.12683706</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.001473304</internalNodes>
          <leafValues>0.551431358 -0.068395175</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.00513777975</internalNodes>
          <leafValues>-0.236969724 0.162414566</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0209725425</internalNodes>
          <leafValues>0.269576192 -0.145799175</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.0821192563</internalNodes>
          <leafValues>0.551438391 -0.0775458217</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00167100248</internalNodes>
          <leafValues>-0.675253332 0.0642946139</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.00156439166</internalNodes>
          <leafValues>0.297084481 -0.146888822</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.0102397874</internalNodes>
          <leafValues>0.514597118 -0.0721621886</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00618813094</internalNodes>
          <leafValues>0.506148338 -0.0683393031</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.00194605254</internalNodes>
          <leafValues>0.184101611 -0.241390124</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.0258626807</internalNodes>
          <leafValues>0.0813789293 -0.422332078</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.0178537462</internalNodes>
          <leafValues>-0.559177101 0.0580666512</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.00123260147</internalNodes>
          <leafValues>-0.170291916 0.236437425</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.00204368122</internalNodes>
          <leafValues>0.312649995 -0.122070119</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.0121404864</internalNodes>
          <leafValues>-0.903171659 0.041325409</leafValues></_>
        <_>
          <internalNodes>0 -1 129 -0.00100035383</internalNodes>
          <leafValues>-0.492729306 0.0678106546</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.246163189</internalNodes>
          <leafValues>-0.833123624 0.0407641716</leafValues></_>
        <_>
          <internalNodes>0 -1 131 1.02138529e-05</internalNodes>
          <leafValues>-0.221035972 0.162870318</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>90</maxWeakCount>
      <stageThreshold>-0.939691901</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 132 -0.156257942</internalNodes>
          <leafValues>0.421628177 -0.538965046</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.00386838452</internalNodes>
          <leafValues>-0.171788469 0.358359486</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.0461875908</internalNodes>
          <leafValues>0.14618808 -0.330283642</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.00945716724</internalNodes>
          <leafValues>-0.0507234 0.475805849</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.0111270752</internalNodes>
          <leafValues>0.314189434 -0.122188382</leafValues></_>
        <_>
          <internalNodes>0 -1 137 0.000209217615</internalNodes>
          <leafValues>0.13733831 -0.336524159</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00237912289</internalNodes>
          <leafValues>0.0849626437 -0.491792619</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.00238959095</internalNodes>
          <leafValues>0.355374694 -0.0827710852</leafValues></_>
        <_>
          <internalNodes>0 -1 139 0.000546448398</internalNodes>
          <leafValues>0.138294905 -0.272759736</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.000804410083</internalNodes>
          <leafValues>-0.311729223 0.150616452</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.00180845195</internalNodes>
          <leafValues>0.396932364 -0.0947675258</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.00190048118</internalNodes>
          <leafValues>0.23466149 -0.153725535</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.06606704</internalNodes>
          <leafValues>0.315812111 -0.112636201</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00119943428</internalNodes>
          <leafValues>0.31246984 -0.1174694</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0891275853</internalNodes>
          <leafValues>0.609152257 -0.066657342</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.0450435579</internalNodes>
          <leafValues>0.196696535 -0.201402053</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.00155009003</internalNodes>
          <leafValues>0.559928417 -0.0554615445</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.000267032767</internalNodes>
          <leafValues>-0.512378633 0.0743277371</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00218784926</internalNodes>
          <leafValues>0.255834013 -0.134713441</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00374530908</internalNodes>
          <leafValues>0.122347258 -0.265861422</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0238546599</internalNodes>
          <leafValues>0.350248814 -0.109117784</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.00289418967</internalNodes>
          <leafValues>-0.077055268 0.396982491</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.00190825679</internalNodes>
          <leafValues>0.0772454515 -0.430742443</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.000429873122</internalNodes>
          <leafValues>-0.371458381 0.0835752189</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00940621737</internalNodes>
          <leafValues>0.579172075 -0.0656766742</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00213456107</internalNodes>
          <leafValues>0.419814348 -0.0700956732</leafValues></_>
        <_>
          <internalNodes>0 -1 156 0.168610632</internalNodes>
          <leafValues>0.0854389891 -0.420503169</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.0330138542</internalNodes>
          <leafValues>-0.0936774611 0.382264197</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00161222788</internalNodes>
          <leafValues>-0.638858914 0.0509509929</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.00879337825</internalNodes>
          <leafValues>0.572323143 -0.0624557249</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.00693490356</internalNodes>
          <leafValues>0.388744831 -0.0817950591</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.0308811963</internalNodes>
          <leafValues>-0.742758214 0.0422773957</leafValues></_>
        <_>
          <internalNodes>0 -1 162 0.000484480057</internalNodes>
          <leafValues>-0.139217496 0.23702547</leafValues></_>
        <_>
          <internalNodes>0 -1 163 0.000826625735</internalNodes>
          <leafValues>0.109818786 -0.308967859</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.000740350981</internalNodes>
          <leafValues>-0.104609869 0.288787931</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.00173603639</internalNodes>
          <leafValues>-0.0918019935 0.382991374</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00834255852</internalNodes>
          <leafValues>0.403971791 -0.0810986683</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.000335050863</internalNodes>
          <leafValues>0.104876466 -0.330007046</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00183518208</internalNodes>
          <leafValues>0.0447353795 -0.557425916</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.00132638076</internalNodes>
          <leafValues>0.22292611 -0.124832936</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.00589208491</internalNodes>
          <leafValues>0.261973083 -0.117845252</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.0989581123</internalNodes>
          <leafValues>-0.636483669 0.0509042181</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.00221703434</internalNodes>
          <leafValues>0.0581312105 -0.464080811</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00180242467</internalNodes>
          <leafValues>-0.558930278 0.0504635386</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.000814210158</internalNodes>
          <leafValues>0.187282845 -0.149297595</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00184826599</internalNodes>
          <leafValues>0.132399812 -0.230792642</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.00606167456</internalNodes>
          <leafValues>-0.071006462 0.451620996</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.00179928448</internalNodes>
          <leafValues>0.236844495 -0.119671941</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00736917462</internalNodes>
          <leafValues>0.225300476 -0.123949096</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.000268492789</internalNodes>
          <leafValues>0.0940237418 -0.302151531</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0095108673</internalNodes>
          <leafValues>0.205117941 -0.146370366</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.0050070053</internalNodes>
          <leafValues>-0.0487568155 0.582545042</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.000525744981</internalNodes>
          <leafValues>-0.243007764 0.115649454</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.00144102401</internalNodes>
          <leafValues>0.252949238 -0.109990522</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.000881022424</internalNodes>
          <leafValues>0.215502024 -0.12287847</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.0985637084</internalNodes>
          <leafValues>0.0312561803 -0.901929557</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.0018647447</internalNodes>
          <leafValues>0.243014112 -0.12157809</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.00110010977</internalNodes>
          <leafValues>-0.194687694 0.188539758</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.00390558713</internalNodes>
          <leafValues>0.165528238 -0.166552529</leafValues></_>
        <_>
          <internalNodes>0 -1 82 0.00861353055</internalNodes>
          <leafValues>-0.0506606698 0.56973511</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.0727882832</internalNodes>
          <leafValues>0.442852587 -0.0697071478</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.0119407307</internalNodes>
          <leafValues>0.292681754 -0.103989631</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.0211307965</internalNodes>
          <leafValues>0.302436978 -0.0955762714</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00331968162</internalNodes>
          <leafValues>0.394727707 -0.0706989467</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.000418955344</internalNodes>
          <leafValues>0.141921103 -0.227612197</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.0031768817</internalNodes>
          <leafValues>0.151311263 -0.183842123</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.00579233281</internalNodes>
          <leafValues>-0.0799539536 0.419476509</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.000674176961</internalNodes>
          <leafValues>-0.174559101 0.183394045</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.00239430508</internalNodes>
          <leafValues>-0.11469087 0.281613767</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00133341947</internalNodes>
          <leafValues>-0.5257954 0.0583250709</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0720343441</internalNodes>
          <leafValues>-0.702316046 0.0345854014</leafValues></_>
        <_>
          <internalNodes>0 -1 195 0.000249370496</internalNodes>
          <leafValues>0.0512638725 -0.448991597</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.00214920565</internalNodes>
          <leafValues>0.215397805 -0.123200081</leafValues></_>
        <_>
          <internalNodes>0 -1 197 0.00417806813</internalNodes>
          <leafValues>-0.0484029241 0.520167887</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00452249032</internalNodes>
          <leafValues>0.287265241 -0.090357855</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00129556761</internalNodes>
          <leafValues>-0.117525063 0.23499617</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.121282503</internalNodes>
          <leafValues>0.263292521 -0.108195841</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.00182256929</internalNodes>
          <leafValues>0.181608304 -0.183438763</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.000123171281</internalNodes>
          <leafValues>-0.335014433 0.106708162</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.00231883745</internalNodes>
          <leafValues>-0.453563094 0.056695573</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00159160327</internalNodes>
          <leafValues>0.295648575 -0.101371773</leafValues></_>
        <_>
          <internalNodes>0 -1 203 9.79546166e-06</internalNodes>
          <leafValues>-0.127125472 0.203446314</leafValues></_>
        <_>
          <internalNodes>0 -1 204 -0.0014977851</internalNodes>
          <leafValues>0.218929261 -0.115412742</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.000211471532</internalNodes>
          <leafValues>0.111881591 -0.240683094</leafValues></_>
        <_>
          <internalNodes>0 -1 206 -0.0251043849</internalNodes>
          <leafValues>0.793124378 -0.0320068672</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00203649886</internalNodes>
          <leafValues>-0.166738376 0.167564034</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.0015204103</internalNodes>
          <leafValues>-0.348912001 0.0713023022</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.000186587509</internalNodes>
          <leafValues>0.176786095 -0.157739729</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00173385965</internalNodes>
          <leafValues>0.371913075 -0.0656412765</leafValues></_>
        <_>
          <internalNodes>0 -1 211 -0.00125300791</internalNodes>
          <leafValues>0.180056199 -0.140838966</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>117</maxWeakCount>
      <stageThreshold>-0.913266122</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 212 -0.0704322159</internalNodes>
          <leafValues>0.279770434 -0.497503489</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.081908673</internalNodes>
          <leafValues>-0.154438078 0.428474098</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.000185483863</internalNodes>
          <leafValues>0.0869289488 -0.401834011</leafValues></_>
        <_>
          <internalNodes>0 -1 214 -0.000166175334</internalNodes>
          <leafValues>-0.362422556 0.134482637</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.000833813683</internalNodes>
          <leafValues>-0.146060124 0.212668732</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.0001445784</internalNodes>
          <leafValues>0.0972306803 -0.325206369</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00141100504</internalNodes>
          <leafValues>-0.0575752556 0.413218945</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.00828628987</internalNodes>
          <leafValues>0.291624457 -0.109978884</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.000121575329</internalNodes>
          <leafValues>0.180420205 -0.184970722</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -0.000133049121</internalNodes>
          <leafValues>-0.289657742 0.0890743211</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00294799404</internalNodes>
          <leafValues>-0.600877285 0.0369741209</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.41292578</internalNodes>
          <leafValues>-0.768049955 0.0258103758</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.000350379036</internalNodes>
          <leafValues>0.211224794 -0.131397963</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.0630075261</internalNodes>
          <leafValues>0.263762623 -0.116215907</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00325507624</internalNodes>
          <leafValues>0.146392882 -0.196178228</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.00513310172</internalNodes>
          <leafValues>-0.0733997077 0.431303531</leafValues></_>
        <_>
          <internalNodes>0 -1 225 -0.00653786212</internalNodes>
          <leafValues>0.322581917 -0.0930515826</leafValues></_>
        <_>
          <internalNodes>0 -1 226 0.000348271074</internalNodes>
          <leafValues>0.0984139889 -0.304740757</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.000148146806</internalNodes>
          <leafValues>0.0826924592 -0.315623164</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.000338489073</internalNodes>
          <leafValues>-0.11716675 0.241155088</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00154515379</internalNodes>
          <leafValues>0.545593321 -0.0690696612</leafValues></_>
        <_>
          <internalNodes>0 -1 229 -0.000632838113</internalNodes>
          <leafValues>0.237090603 -0.102797195</leafValues></_>
        <_>
          <internalNodes>0 -1 19 0.00160914229</internalNodes>
          <leafValues>0.0648918524 -0.420776099</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00122632692</internalNodes>
          <leafValues>0.301554054 -0.087871246</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00105594576</internalNodes>
          <leafValues>0.163144708 -0.157760397</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.0066036447</internalNodes>
          <leafValues>0.266937554 -0.103230797</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -9.03949549e-05</internalNodes>
          <leafValues>-0.295387298 0.0806095451</leafValues></_>
        <_>
          <internalNodes>0 -1 233 -0.00389542407</internalNodes>
          <leafValues>0.20764479 -0.112000629</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00186498929</internalNodes>
          <leafValues>-0.225611299 0.111247331</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.000102649195</internalNodes>
          <leafValues>-0.305273473 0.0728267953</leafValues></_>
        <_>
          <internalNodes>0 -1 234 -0.00329824211</internalNodes>
          <leafValues>0.330703676 -0.0694969669</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.0124685103</internalNodes>
          <leafValues>-0.101300061 0.269347131</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.000571164652</internalNodes>
          <leafValues>0.198246032 -0.120831676</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.000253923296</internalNodes>
          <leafValues>-0.273845345 0.0803134739</leafValues></_>
        <_>
          <internalNodes>0 -1 237 0.00225568609</internalNodes>
          <leafValues>-0.101237968 0.219156355</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0463215224</internalNodes>
          <leafValues>0.593129635 -0.0375305861</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.00084752508</internalNodes>
          <leafValues>0.0689464062 -0.390182912</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.00587766245</internalNodes>
          <leafValues>-0.0961177945 0.252144396</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.0651213974</internalNodes>
          <leafValues>0.551086068 -0.0397578999</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0112376567</internalNodes>
          <leafValues>0.25512442 -0.0846212506</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.704570472</internalNodes>
          <leafValues>-0.773482203 0.0304051396</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.0286883563</internalNodes>
          <leafValues>0.0545094498 -0.353865921</leafValues></_>
        <_>
          <internalNodes>0 -1 136 -0.0146007985</internalNodes>
          <leafValues>0.260089099 -0.085642755</leafValues></_>
        <_>
          <internalNodes>0 -1 245 -0.0356402919</internalNodes>
          <leafValues>-0.512349665 0.0409355126</leafValues></_>
        <_>
          <internalNodes>0 -1 246 0.00321735116</internalNodes>
          <leafValues>-0.0777841285 0.295980066</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.0758586228</internalNodes>
          <leafValues>-0.0345753357 0.617985904</leafValues></_>
        <_>
          <internalNodes>0 -1 248 -0.00128754834</internalNodes>
          <leafValues>-0.567541301 0.0375056043</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.00166574167</internalNodes>
          <leafValues>0.075270541 -0.271337003</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.00104204891</internalNodes>
          <leafValues>0.35751617 -0.0728023276</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.00584808318</internalNodes>
          <leafValues>-0.382050872 0.0588375703</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.00285655539</internalNodes>
          <leafValues>0.140321031 -0.156159714</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.0109884348</internalNodes>
          <leafValues>0.0395670645 -0.568172812</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.000234785257</internalNodes>
          <leafValues>0.114970155 -0.19540295</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.000557608902</internalNodes>
          <leafValues>0.180499613 -0.124572605</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.000109633322</internalNodes>
          <leafValues>0.070658654 -0.319103777</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.000901967345</internalNodes>
          <leafValues>-0.117465816 0.183599755</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.00124835747</internalNodes>
          <leafValues>-0.162165463 0.151061058</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.000151191984</internalNodes>
          <leafValues>0.233421713 -0.140335113</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00767642818</internalNodes>
          <leafValues>0.554043353 -0.0394302681</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.000989539549</internalNodes>
          <leafValues>-0.134891868 0.178628877</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00152046583</internalNodes>
          <leafValues>-0.146668032 0.152954534</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00115228095</internalNodes>
          <leafValues>0.285372823 -0.0743809193</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00578786852</internalNodes>
          <leafValues>-0.333600372 0.0676107332</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.00376459793</internalNodes>
          <leafValues>-0.0422573723 0.518205106</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.00382457627</internalNodes>
          <leafValues>-0.423448831 0.0521792434</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.0921898335</internalNodes>
          <leafValues>0.0247596819 -0.817561686</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.00522531522</internalNodes>
          <leafValues>0.232402608 -0.10038121</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.0232984796</internalNodes>
          <leafValues>-0.383077443 0.0577126145</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.0191118587</internalNodes>
          <leafValues>-0.0338922516 0.711974025</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.000626925612</internalNodes>
          <leafValues>-0.124533176 0.179214865</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.00199770555</internalNodes>
          <leafValues>0.35997352 -0.0601775907</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.000100995589</internalNodes>
          <leafValues>0.0752991885 -0.301780015</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.00179103354</internalNodes>
          <leafValues>0.223737106 -0.0970330164</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.000538790831</internalNodes>
          <leafValues>-0.183786318 0.124862708</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.00226135971</internalNodes>
          <leafValues>0.0676700398 -0.321036488</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.00186891679</internalNodes>
          <leafValues>0.307129383 -0.0697114989</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.00660640933</internalNodes>
          <leafValues>0.0443819314 -0.492227346</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0205319412</internalNodes>
          <leafValues>-0.054409802 0.406544536</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.00408329908</internalNodes>
          <leafValues>0.109025933 -0.248966128</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00132708554</internalNodes>
          <leafValues>0.342598051 -0.0789727047</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.00461178459</internalNodes>
          <leafValues>0.242397577 -0.082981281</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.000124747705</internalNodes>
          <leafValues>0.0687366277 -0.322300851</leafValues></_>
        <_>
          <internalNodes>0 -1 282 0.000159152463</internalNodes>
          <leafValues>-0.178833723 0.123793304</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.125333518</internalNodes>
          <leafValues>-0.0468054116 0.475619495</leafValues></_>
        <_>
          <internalNodes>0 -1 135 0.0172500983</internalNodes>
          <leafValues>-0.0474546626 0.424258977</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.00217490317</internalNodes>
          <leafValues>-0.176912084 0.129539505</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0456920564</internalNodes>
          <leafValues>0.0419190042 -0.606081545</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.000138089177</internalNodes>
          <leafValues>0.0697913915 -0.260996193</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.00259483932</internalNodes>
          <leafValues>0.310506672 -0.0682002753</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.00178659428</internalNodes>
          <leafValues>-0.231564522 0.0865628794</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.221273124</internalNodes>
          <leafValues>0.0171379615 -0.957306564</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.00739433523</internalNodes>
          <leafValues>-0.131850392 0.167418912</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00661230739</internalNodes>
          <leafValues>-0.0706064031 0.318451911</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.000187630561</internalNodes>
          <leafValues>0.155194595 -0.128224477</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.00760883372</internalNodes>
          <leafValues>0.114300281 -0.197059691</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00293852203</internalNodes>
          <leafValues>-0.0674998909 0.350543529</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.00214982359</internalNodes>
          <leafValues>-0.162109792 0.147256687</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.000682186102</internalNodes>
          <leafValues>0.0714017451 -0.283569485</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.00157131162</internalNodes>
          <leafValues>-0.107248046 0.198649347</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.00197057612</internalNodes>
          <leafValues>0.152515337 -0.156714976</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.00117472443</internalNodes>
          <leafValues>-0.3667472 0.0598193705</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.0139129758</internalNodes>
          <leafValues>0.35343799 -0.0665297359</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.0153048709</internalNodes>
          <leafValues>0.458106667 -0.0473326109</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.00170730799</internalNodes>
          <leafValues>0.067169778 -0.354338229</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.0171098541</internalNodes>
          <leafValues>-0.0443090983 0.521417439</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00190571765</internalNodes>
          <leafValues>-0.620069921 0.0367493927</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.00522254035</internalNodes>
          <leafValues>0.153760284 -0.133398101</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.021815218</internalNodes>
          <leafValues>0.389370859 -0.0570347756</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.109441459</internalNodes>
          <leafValues>-0.979565859 0.0248115677</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.00181496632</internalNodes>
          <leafValues>0.276094615 -0.0922063962</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.00112717133</internalNodes>
          <leafValues>0.0580619574 -0.367575943</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.00286593148</internalNodes>
          <leafValues>0.277360857 -0.0763975233</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00541543495</internalNodes>
          <leafValues>0.189946353 -0.114515752</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0156261623</internalNodes>
          <leafValues>0.0566666164 -0.414336085</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.00359197985</internalNodes>
          <leafValues>-0.045831617 0.518779516</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.000972426147</internalNodes>
          <leafValues>0.270928264 -0.0719627291</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.106066301</internalNodes>
          <leafValues>0.0217076112 -0.977099419</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>127</maxWeakCount>
      <stageThreshold>-0.649660468</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 313 0.0293030664</internalNodes>
          <leafValues>-0.344285727 0.280658424</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.0115895402</internalNodes>
          <leafValues>-0.068529211 0.538472772</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.000143264551</internalNodes>
          <leafValues>-0.280670494 0.125131577</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.00102093327</internalNodes>
          <leafValues>0.404877037 -0.0561435968</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.00530314213</internalNodes>
          <leafValues>-0.0783840492 0.387550712</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.000270679797</internalNodes>
          <leafValues>0.116344891 -0.217077672</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.0513973422</internalNodes>
          <leafValues>-0.460754186 0.0668300241</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.00273389951</internalNodes>
          <leafValues>0.410227627 -0.044312831</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.000753567612</internalNodes>
          <leafValues>0.343275458 -0.0767162219</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.00320555386</internalNodes>
          <leafValues>0.12396726 -0.201873615</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.000294377765</internalNodes>
          <leafValues>-0.393510282 0.0755781159</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00204959791</internalNodes>
          <leafValues>-0.0868007466 0.339636713</leafValues></_>
        <_>
          <internalNodes>0 -1 324 -0.191148564</internalNodes>
          <leafValues>0.351828963 -0.0870397016</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.027095573</internalNodes>
          <leafValues>0.0515651926 -0.531610072</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.0352689549</internalNodes>
          <leafValues>-0.0659377053 0.445649475</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.00205390155</internalNodes>
          <leafValues>0.276863664 -0.088897042</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0423674062</internalNodes>
          <leafValues>-0.431018651 0.0591139831</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.000704290462</internalNodes>
          <leafValues>-0.0751318485 0.323925883</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.0163685009</internalNodes>
          <leafValues>-0.0456612185 0.416622221</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.00589027349</internalNodes>
          <leafValues>-0.544434965 0.0470052026</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.000536473468</internalNodes>
          <leafValues>-0.0808825493 0.318010032</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.001048901</internalNodes>
          <leafValues>0.18671529 -0.0975784138</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0469406843</internalNodes>
          <leafValues>0.577902555 -0.043206282</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.0338038988</internalNodes>
          <leafValues>-0.0784005672 0.286797643</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.0036611401</internalNodes>
          <leafValues>-0.695245802 0.0288797487</leafValues></_>
        <_>
          <internalNodes>0 -1 336 -0.00323793385</internalNodes>
          <leafValues>0.291530341 -0.0759781078</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.0358155593</internalNodes>
          <leafValues>0.0959554613 -0.243721902</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.00242547644</internalNodes>
          <leafValues>0.343231469 -0.0712870359</leafValues></_>
        <_>
          <internalNodes>0 -1 339 -0.064601779</internalNodes>
          <leafValues>-0.285812229 0.0721807033</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.191730976</internalNodes>
          <leafValues>-0.987043977 0.0177407227</leafValues></_>
        <_>
          <internalNodes>0 -1 341 -0.0865265951</internalNodes>
          <leafValues>-0.594364107 0.0291990265</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.00219199574</internalNodes>
          <leafValues>0.0616050027 -0.343022823</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.000166361482</internalNodes>
          <leafValues>0.0736745298 -0.277960569</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.0068929675</internalNodes>
          <leafValues>0.416798681 -0.0493985675</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.000518707326</internalNodes>
          <leafValues>-0.155389786 0.134671822</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0761372596</internalNodes>
          <leafValues>0.470180869 -0.0551129244</leafValues></_>
        <_>
          <internalNodes>0 -1 346 0.000622501946</internalNodes>
          <leafValues>-0.132901251 0.180932254</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.641843081</internalNodes>
          <leafValues>0.574616551 -0.0325008892</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00606011972</internalNodes>
          <leafValues>0.301989079 -0.0735442415</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.00168471609</internalNodes>
          <leafValues>-0.129237279 0.161399096</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.0352384523</internalNodes>
          <leafValues>0.271638185 -0.0716610551</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.00104408816</internalNodes>
          <leafValues>0.318012178 -0.0655499026</leafValues></_>
        <_>
          <internalNodes>0 -1 352 -0.166252166</internalNodes>
          <leafValues>0.421213001 -0.0511101037</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00176060188</internalNodes>
          <leafValues>0.322223306 -0.0649130642</leafValues></_>
        <_>
          <internalNodes>0 -1 354 0.00115433405</internalNodes>
          <leafValues>0.110995784 -0.203182608</leafValues></_>
        <_>
          <internalNodes>0 -1 355 0.181911588</internalNodes>
          <leafValues>-0.0243834984 0.748491943</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00262709195</internalNodes>
          <leafValues>0.261893213 -0.0736853853</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.0013346679</internalNodes>
          <leafValues>0.557289064 -0.0327479728</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.00112520228</internalNodes>
          <leafValues>-0.256226897 0.0858108103</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.00980339572</internalNodes>
          <leafValues>0.237458974 -0.11056792</leafValues></_>
        <_>
          <internalNodes>0 -1 360 0.000672618859</internalNodes>
          <leafValues>0.115948886 -0.228993163</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.00792201702</internalNodes>
          <leafValues>0.621406674 -0.0387228467</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.000615646597</internalNodes>
          <leafValues>0.0664153099 -0.300188541</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.0010174769</internalNodes>
          <leafValues>-0.122982554 0.159756109</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00226928666</internalNodes>
          <leafValues>0.156731769 -0.14201957</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.115576163</internalNodes>
          <leafValues>0.403837234 -0.0473698042</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.0487044156</internalNodes>
          <leafValues>-0.149170384 0.148116395</leafValues></_>
        <_>
          <internalNodes>0 -1 366 0.00995879434</internalNodes>
          <leafValues>0.0415189229 -0.57482183</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.000766547339</internalNodes>
          <leafValues>-0.0761715323 0.303997874</leafValues></_>
        <_>
          <internalNodes>0 -1 368 -0.0431092754</internalNodes>
          <leafValues>-0.369256735 0.0590617508</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.00143163768</internalNodes>
          <leafValues>0.176174656 -0.117738359</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.000519535271</internalNodes>
          <leafValues>0.172337189 -0.11093276</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.00111083954</internalNodes>
          <leafValues>-0.222361937 0.088773571</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.000835872721</internalNodes>
          <leafValues>-0.115567401 0.166368574</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.00010311712</internalNodes>
          <leafValues>0.123439752 -0.168410152</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.0017466346</internalNodes>
          <leafValues>-0.687182069 0.0294846985</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0012060341</internalNodes>
          <leafValues>0.18556866 -0.0996928737</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.00207370124</internalNodes>
          <leafValues>-0.0977147445 0.24293828</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.0177867673</internalNodes>
          <leafValues>0.118042067 -0.171040073</leafValues></_>
        <_>
          <internalNodes>0 -1 377 0.0141981933</internalNodes>
          <leafValues>0.0727224648 -0.269442409</leafValues></_>
        <_>
          <internalNodes>0 -1 378 -0.00620257668</internalNodes>
          <leafValues>0.31429556 -0.0668446198</leafValues></_>
        <_>
          <internalNodes>0 -1 379 -0.000596180442</internalNodes>
          <leafValues>0.253566712 -0.0774267465</leafValues></_>
        <_>
          <internalNodes>0 -1 380 0.000686092651</internalNodes>
          <leafValues>-0.0957389027 0.207462445</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -9.25003988e-05</internalNodes>
          <leafValues>-0.260292083 0.0801738501</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.00180560956</internalNodes>
          <leafValues>0.070680216 -0.262790382</leafValues></_>
        <_>
          <internalNodes>0 -1 382 0.0184468403</internalNodes>
          <leafValues>0.0598057099 -0.331050277</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.0118443472</internalNodes>
          <leafValues>-0.0443995744 0.539859831</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.00934547745</internalNodes>
          <leafValues>-0.0512083955 0.337269396</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.00518024946</internalNodes>
          <leafValues>0.471665889 -0.039765913</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.000964157865</internalNodes>
          <leafValues>0.374999911 -0.0471401922</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.00145723508</internalNodes>
          <leafValues>-0.333206147 0.0615051687</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00127049675</internalNodes>
          <leafValues>0.468850374 -0.0443005487</leafValues></_>
        <_>
          <internalNodes>0 -1 389 -0.0105563542</internalNodes>
          <leafValues>-0.685748577 0.0350929275</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.000841701753</internalNodes>
          <leafValues>-0.0670967028 0.316996425</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.000365684973</internalNodes>
          <leafValues>0.0490089133 -0.391697615</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.00249171024</internalNodes>
          <leafValues>0.263069421 -0.0723946989</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.0113647664</internalNodes>
          <leafValues>-0.0387956649 0.480387777</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.123908713</internalNodes>
          <leafValues>-0.475768954 0.0455965959</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.00182431249</internalNodes>
          <leafValues>0.0567036532 -0.309909195</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.000652726332</internalNodes>
          <leafValues>-0.0969973803 0.185728222</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00749393366</internalNodes>
          <leafValues>0.399315298 -0.0464384109</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.224109709</internalNodes>
          <leafValues>0.689343154 -0.0259179268</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.00184243079</internalNodes>
          <leafValues>0.240344644 -0.079849571</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.000127732274</internalNodes>
          <leafValues>0.0847913921 -0.285272777</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.0152155785</internalNodes>
          <leafValues>-0.917867064 0.0217179246</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.253607273</internalNodes>
          <leafValues>0.0167271588 -0.780938387</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.000914593344</internalNodes>
          <leafValues>-0.18787314 0.0972855911</leafValues></_>
        <_>
          <internalNodes>0 -1 403 -0.00167876109</internalNodes>
          <leafValues>0.221149862 -0.106957905</leafValues></_>
        <_>
          <internalNodes>0 -1 404 0.00589204347</internalNodes>
          <leafValues>-0.0650164634 0.311563671</leafValues></_>
        <_>
          <internalNodes>0 -1 405 0.0416126102</internalNodes>
          <leafValues>-0.0596157685 0.317244112</leafValues></_>
        <_>
          <internalNodes>0 -1 406 -0.00241388613</internalNodes>
          <leafValues>0.112617552 -0.197584227</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.0025009613</internalNodes>
          <leafValues>0.28505528 -0.076764524</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0483546443</internalNodes>
          <leafValues>-0.0271916986 0.676016927</leafValues></_>
        <_>
          <internalNodes>0 -1 408 -0.00234956481</internalNodes>
          <leafValues>-0.652317166 0.0332622156</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00536140241</internalNodes>
          <leafValues>0.193162128 -0.0998544917</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.031764403</internalNodes>
          <leafValues>0.030067604 -0.624222875</leafValues></_>
        <_>
          <internalNodes>0 -1 411 0.00464902911</internalNodes>
          <leafValues>-0.0794831961 0.253883064</leafValues></_>
        <_>
          <internalNodes>0 -1 412 -0.00997213088</internalNodes>
          <leafValues>-0.225898579 0.0941791981</leafValues></_>
        <_>
          <internalNodes>0 -1 413 0.0686716139</internalNodes>
          <leafValues>0.0647644624 -0.318878919</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.00872212369</internalNodes>
          <leafValues>-0.071139425 0.342758656</leafValues></_>
        <_>
          <internalNodes>0 -1 415 0.0676258653</internalNodes>
          <leafValues>0.0367235653 -0.567805707</leafValues></_>
        <_>
          <internalNodes>0 -1 416 -0.001427487</internalNodes>
          <leafValues>0.436253667 -0.0440081842</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.00114270812</internalNodes>
          <leafValues>0.068702966 -0.268700063</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.00219560135</internalNodes>
          <leafValues>-0.0516427942 0.357172251</leafValues></_>
        <_>
          <internalNodes>0 -1 419 -0.0239464529</internalNodes>
          <leafValues>0.264236867 -0.082394354</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.00302626379</internalNodes>
          <leafValues>0.0473861285 -0.454973102</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.078023605</internalNodes>
          <leafValues>0.784406364 -0.0261080302</leafValues></_>
        <_>
          <internalNodes>0 -1 422 0.164114818</internalNodes>
          <leafValues>-0.0139574651 0.905395269</leafValues></_>
        <_>
          <internalNodes>0 -1 423 0.0584402978</internalNodes>
          <leafValues>0.116975136 -0.176057562</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.00116761308</internalNodes>
          <leafValues>-0.20483464 0.129324839</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.0198316202</internalNodes>
          <leafValues>0.217220396 -0.0878497586</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.0251329765</internalNodes>
          <leafValues>0.085115917 -0.254970849</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.000262035173</internalNodes>
          <leafValues>0.118392028 -0.18651548</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.000274185441</internalNodes>
          <leafValues>0.216176406 -0.0922339782</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00119449897</internalNodes>
          <leafValues>-0.122463629 0.150692508</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.00506440084</internalNodes>
          <leafValues>0.0325118266 -0.601842284</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.00406943727</internalNodes>
          <leafValues>-0.657049537 0.0259351451</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>12 2 8 15 -1.</_>
        <_>12 7 8 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 12 1 -1.</_>
        <_>6 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 9 12 2 -1.</_>
        <_>21 9 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 6 7 -1.</_>
        <_>24 6 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 9 6 -1.</_>
        <_>3 10 3 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 9 5 -1.</_>
        <_>22 12 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 6 10 -1.</_>
        <_>8 9 3 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 17 4 -1.</_>
        <_>6 22 17 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 6 6 -1.</_>
        <_>17 3 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 10 6 -1.</_>
        <_>9 18 10 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 6 8 -1.</_>
        <_>2 4 2 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 17 9 -1.</_>
        <_>3 14 17 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 7 6 -1.</_>
        <_>10 6 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 6 8 -1.</_>
        <_>7 5 6 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 23 10 -1.</_>
        <_>3 19 23 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 16 2 8 -1.</_>
        <_>14 20 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 10 2 -1.</_>
        <_>23 7 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 4 12 -1.</_>
        <_>13 10 4 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 5 3 4 -1.</_>
        <_>13 5 1 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 10 -1.</_>
        <_>12 3 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 12 4 2 -1.</_>
        <_>25 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 12 18 -1.</_>
        <_>5 2 4 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 16 6 4 -1.</_>
        <_>16 16 3 2 2.</_>
        <_>19 18 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 8 4 -1.</_>
        <_>9 5 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 17 6 -1.</_>
        <_>7 5 17 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 12 19 -1.</_>
        <_>10 4 4 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 2 4 -1.</_>
        <_>8 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 6 2 -1.</_>
        <_>20 9 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 10 2 -1.</_>
        <_>5 9 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 8 2 -1.</_>
        <_>7 15 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 10 18 -1.</_>
        <_>9 9 10 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 18 5 -1.</_>
        <_>16 4 6 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 4 3 -1.</_>
        <_>3 11 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 6 6 -1.</_>
        <_>13 5 2 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 4 8 -1.</_>
        <_>8 18 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 5 8 -1.</_>
        <_>11 19 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 9 14 -1.</_>
        <_>22 2 3 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 2 8 -1.</_>
        <_>11 20 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 27 9 -1.</_>
        <_>0 10 27 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 15 12 -1.</_>
        <_>6 6 15 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 15 6 6 -1.</_>
        <_>21 15 3 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 0 10 23 -1.</_>
        <_>23 0 5 23 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 24 8 -1.</_>
        <_>12 2 8 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 10 3 -1.</_>
        <_>9 3 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 6 2 -1.</_>
        <_>11 16 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 21 6 3 -1.</_>
        <_>12 22 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 21 6 -1.</_>
        <_>1 12 21 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 21 7 -1.</_>
        <_>8 2 7 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 12 6 4 -1.</_>
        <_>10 14 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 6 3 -1.</_>
        <_>19 4 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 22 2 -1.</_>
        <_>15 13 11 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 6 3 -1.</_>
        <_>4 12 2 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 10 6 -1.</_>
        <_>22 6 5 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 17 4 -1.</_>
        <_>6 20 17 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 11 14 -1.</_>
        <_>9 8 11 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 15 6 -1.</_>
        <_>10 3 15 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 17 3 6 -1.</_>
        <_>15 20 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 22 4 2 -1.</_>
        <_>11 23 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 15 9 -1.</_>
        <_>7 5 15 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 3 3 -1.</_>
        <_>13 6 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 6 12 -1.</_>
        <_>2 7 2 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 27 9 -1.</_>
        <_>9 7 9 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 10 1 -1.</_>
        <_>23 12 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 26 6 -1.</_>
        <_>1 16 26 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 8 5 -1.</_>
        <_>24 8 4 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 13 3 -1.</_>
        <_>9 17 13 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 9 5 -1.</_>
        <_>7 15 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 1 8 -1.</_>
        <_>10 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 20 2 -1.</_>
        <_>6 0 10 1 2.</_>
        <_>16 1 10 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 12 18 -1.</_>
        <_>10 10 12 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 3 6 9 -1.</_>
        <_>24 3 2 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 5 13 9 -1.</_>
        <_>6 8 13 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 5 4 -1.</_>
        <_>13 19 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 16 5 6 -1.</_>
        <_>16 19 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 4 4 -1.</_>
        <_>15 17 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 9 9 -1.</_>
        <_>9 6 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 8 6 -1.</_>
        <_>11 4 8 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 3 12 -1.</_>
        <_>15 2 1 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 16 3 -1.</_>
        <_>4 20 16 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 3 3 -1.</_>
        <_>14 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 2 10 -1.</_>
        <_>1 9 1 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 9 14 5 -1.</_>
        <_>9 9 7 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 18 2 -1.</_>
        <_>4 1 18 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 3 2 -1.</_>
        <_>12 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 6 1 -1.</_>
        <_>18 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 10 3 -1.</_>
        <_>5 6 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 6 4 -1.</_>
        <_>11 15 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 24 6 -1.</_>
        <_>0 15 24 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 7 24 -1.</_>
        <_>5 12 7 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 18 1 -1.</_>
        <_>11 3 9 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 3 9 -1.</_>
        <_>15 10 3 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 19 6 4 -1.</_>
        <_>5 19 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 22 2 2 -1.</_>
        <_>1 22 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 2 8 -1.</_>
        <_>27 7 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 20 4 4 -1.</_>
        <_>13 22 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 22 1 2 -1.</_>
        <_>25 23 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 15 13 9 -1.</_>
        <_>5 18 13 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 18 22 6 -1.</_>
        <_>3 21 22 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 20 8 3 -1.</_>
        <_>12 21 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 27 12 -1.</_>
        <_>0 7 27 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 27 14 -1.</_>
        <_>0 13 27 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 7 6 -1.</_>
        <_>10 3 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 13 6 4 -1.</_>
        <_>24 13 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 3 6 -1.</_>
        <_>19 10 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 9 1 -1.</_>
        <_>3 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 4 2 -1.</_>
        <_>3 14 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 3 2 2 -1.</_>
        <_>26 4 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 14 3 -1.</_>
        <_>9 22 14 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 1 10 -1.</_>
        <_>17 8 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 17 6 4 -1.</_>
        <_>24 17 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 6 10 2 -1.</_>
        <_>22 6 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 9 -1.</_>
        <_>14 7 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 2 1 -1.</_>
        <_>5 23 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 20 6 -1.</_>
        <_>4 16 20 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 3 13 -1.</_>
        <_>14 1 1 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 3 10 -1.</_>
        <_>25 7 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 22 2 2 -1.</_>
        <_>15 23 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 14 5 -1.</_>
        <_>19 9 7 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 23 9 -1.</_>
        <_>3 3 23 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 3 7 -1.</_>
        <_>13 3 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 2 7 -1.</_>
        <_>1 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 12 2 -1.</_>
        <_>20 6 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 4 10 -1.</_>
        <_>26 5 2 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 4 11 -1.</_>
        <_>7 5 2 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 8 15 -1.</_>
        <_>15 8 4 15 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 22 16 2 -1.</_>
        <_>13 22 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 2 6 -1.</_>
        <_>11 21 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 13 4 10 -1.</_>
        <_>21 13 2 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 0 1 9 -1.</_>
        <_>27 3 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 3 4 -1.</_>
        <_>11 7 1 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 23 15 -1.</_>
        <_>3 14 23 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 8 2 4 -1.</_>
        <_>27 8 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 10 12 -1.</_>
        <_>10 8 10 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 6 3 -1.</_>
        <_>5 11 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 27 10 -1.</_>
        <_>9 4 9 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 16 4 -1.</_>
        <_>6 2 16 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 20 6 -1.</_>
        <_>4 2 20 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 6 1 -1.</_>
        <_>17 2 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 15 6 2 -1.</_>
        <_>22 15 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 22 16 2 -1.</_>
        <_>15 22 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 16 6 1 -1.</_>
        <_>24 16 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 6 4 -1.</_>
        <_>5 13 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 4 15 -1.</_>
        <_>17 6 4 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 3 4 -1.</_>
        <_>16 14 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 9 9 -1.</_>
        <_>9 10 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 21 21 -1.</_>
        <_>13 0 7 21 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 3 2 -1.</_>
        <_>8 23 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 2 1 -1.</_>
        <_>10 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 3 14 -1.</_>
        <_>2 7 1 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 21 2 -1.</_>
        <_>7 8 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 27 6 -1.</_>
        <_>0 4 27 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 8 1 -1.</_>
        <_>9 6 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 3 11 -1.</_>
        <_>10 0 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 20 2 4 -1.</_>
        <_>26 22 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 19 3 -1.</_>
        <_>6 21 19 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 21 6 2 -1.</_>
        <_>14 22 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 15 20 -1.</_>
        <_>6 13 15 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 9 6 -1.</_>
        <_>9 4 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 6 2 -1.</_>
        <_>13 6 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 6 3 -1.</_>
        <_>9 5 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 18 21 3 -1.</_>
        <_>3 19 21 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 6 -1.</_>
        <_>0 2 6 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 8 1 6 -1.</_>
        <_>8 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 21 2 -1.</_>
        <_>7 9 21 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 14 1 4 -1.</_>
        <_>17 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 3 2 -1.</_>
        <_>19 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 20 3 -1.</_>
        <_>4 20 20 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 3 5 -1.</_>
        <_>9 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 10 1 -1.</_>
        <_>11 17 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 11 6 -1.</_>
        <_>8 12 11 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 15 13 -1.</_>
        <_>13 9 5 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 3 8 -1.</_>
        <_>15 3 1 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 6 6 -1.</_>
        <_>4 13 3 3 2.</_>
        <_>7 16 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 21 1 -1.</_>
        <_>14 7 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 4 11 -1.</_>
        <_>2 4 2 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 12 2 -1.</_>
        <_>12 7 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 12 7 -1.</_>
        <_>20 0 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 0 6 1 -1.</_>
        <_>23 0 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 12 12 -1.</_>
        <_>4 1 4 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 22 12 2 -1.</_>
        <_>10 22 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 9 6 1 -1.</_>
        <_>9 9 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 1 12 18 -1.</_>
        <_>12 1 4 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 6 6 -1.</_>
        <_>12 11 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 7 2 10 -1.</_>
        <_>15 12 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 24 2 -1.</_>
        <_>11 4 8 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 3 14 -1.</_>
        <_>9 7 3 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 18 15 3 -1.</_>
        <_>14 18 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 24 6 -1.</_>
        <_>4 16 24 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 21 4 3 -1.</_>
        <_>12 22 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 23 20 1 -1.</_>
        <_>14 23 10 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 8 9 10 -1.</_>
        <_>17 8 3 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 8 4 -1.</_>
        <_>10 4 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 13 4 8 -1.</_>
        <_>26 13 2 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 17 12 2 -1.</_>
        <_>17 17 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 2 7 -1.</_>
        <_>14 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 2 1 2 -1.</_>
        <_>27 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 14 6 5 -1.</_>
        <_>4 14 2 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 9 1 -1.</_>
        <_>10 8 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 18 12 2 -1.</_>
        <_>19 18 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 2 6 -1.</_>
        <_>10 10 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 12 15 -1.</_>
        <_>8 9 12 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 2 6 -1.</_>
        <_>14 3 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 3 5 -1.</_>
        <_>2 11 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 17 2 1 -1.</_>
        <_>4 17 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 17 8 3 -1.</_>
        <_>11 18 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 21 9 1 -1.</_>
        <_>13 21 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 1 14 -1.</_>
        <_>5 11 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 10 10 6 -1.</_>
        <_>18 10 5 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 3 10 -1.</_>
        <_>16 3 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 11 5 2 -1.</_>
        <_>23 12 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 12 4 2 -1.</_>
        <_>26 12 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 6 12 -1.</_>
        <_>3 1 2 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 16 8 -1.</_>
        <_>1 4 8 4 2.</_>
        <_>9 8 8 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 16 6 -1.</_>
        <_>6 11 16 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 2 -1.</_>
        <_>0 1 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 8 2 6 -1.</_>
        <_>26 8 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 20 2 2 -1.</_>
        <_>0 21 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 20 8 1 -1.</_>
        <_>7 20 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 15 9 7 -1.</_>
        <_>7 15 3 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 10 2 11 -1.</_>
        <_>9 10 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 27 18 -1.</_>
        <_>0 12 27 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 12 11 2 -1.</_>
        <_>9 13 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 7 26 9 -1.</_>
        <_>2 10 26 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 24 1 -1.</_>
        <_>11 6 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 4 4 -1.</_>
        <_>12 5 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 14 2 -1.</_>
        <_>20 2 7 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 1 6 -1.</_>
        <_>0 5 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 4 2 2 -1.</_>
        <_>26 5 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 13 2 3 -1.</_>
        <_>27 13 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 4 2 -1.</_>
        <_>15 16 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 3 3 -1.</_>
        <_>1 12 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 8 1 -1.</_>
        <_>8 10 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 6 10 -1.</_>
        <_>2 1 2 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 6 10 -1.</_>
        <_>15 14 3 5 2.</_>
        <_>18 19 3 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 5 3 -1.</_>
        <_>11 19 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 16 18 6 -1.</_>
        <_>5 18 18 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 8 2 -1.</_>
        <_>10 17 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 13 6 3 -1.</_>
        <_>22 13 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 4 9 -1.</_>
        <_>12 4 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 6 2 -1.</_>
        <_>16 8 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 15 2 -1.</_>
        <_>16 13 5 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 12 10 -1.</_>
        <_>4 14 4 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 5 6 -1.</_>
        <_>11 6 5 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 28 18 -1.</_>
        <_>0 6 28 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 16 6 -1.</_>
        <_>14 11 8 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 8 11 -1.</_>
        <_>14 13 4 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 8 3 -1.</_>
        <_>10 17 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 12 10 -1.</_>
        <_>11 3 6 5 2.</_>
        <_>17 8 6 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 3 3 -1.</_>
        <_>12 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 12 8 -1.</_>
        <_>6 5 6 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 22 4 2 -1.</_>
        <_>10 23 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 6 12 -1.</_>
        <_>13 0 2 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 8 11 -1.</_>
        <_>11 10 4 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 12 1 12 -1.</_>
        <_>27 18 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 9 2 -1.</_>
        <_>1 8 9 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 13 4 4 -1.</_>
        <_>10 15 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 2 1 -1.</_>
        <_>15 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 15 5 4 -1.</_>
        <_>22 17 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 9 2 8 -1.</_>
        <_>13 13 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 10 7 4 -1.</_>
        <_>9 12 7 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 13 2 10 -1.</_>
        <_>7 18 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 10 4 2 -1.</_>
        <_>23 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 8 2 -1.</_>
        <_>4 8 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 8 2 -1.</_>
        <_>10 7 4 1 2.</_>
        <_>14 8 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 6 7 -1.</_>
        <_>14 6 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 17 19 6 -1.</_>
        <_>8 20 19 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 26 3 -1.</_>
        <_>2 17 26 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 8 4 12 -1.</_>
        <_>13 14 4 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 4 4 -1.</_>
        <_>11 9 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 6 3 -1.</_>
        <_>6 14 2 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 21 4 3 -1.</_>
        <_>7 22 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 3 1 2 -1.</_>
        <_>24 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 4 6 -1.</_>
        <_>3 10 2 3 2.</_>
        <_>5 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 20 3 -1.</_>
        <_>14 21 10 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 20 2 -1.</_>
        <_>2 9 20 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 20 4 3 -1.</_>
        <_>9 21 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 3 15 -1.</_>
        <_>7 3 1 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 12 5 -1.</_>
        <_>9 4 4 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 27 1 -1.</_>
        <_>9 7 9 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 7 10 1 -1.</_>
        <_>21 7 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 17 25 3 -1.</_>
        <_>2 18 25 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 1 2 -1.</_>
        <_>26 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 2 8 -1.</_>
        <_>21 8 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 21 6 -1.</_>
        <_>4 10 21 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 12 8 -1.</_>
        <_>2 20 12 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 12 6 -1.</_>
        <_>0 19 12 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 1 2 2 -1.</_>
        <_>15 1 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 11 3 6 -1.</_>
        <_>26 11 1 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 26 8 -1.</_>
        <_>2 15 26 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 7 8 -1.</_>
        <_>3 15 7 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 6 8 -1.</_>
        <_>9 13 3 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 12 13 2 -1.</_>
        <_>8 13 13 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 14 4 -1.</_>
        <_>7 9 7 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 7 6 -1.</_>
        <_>9 7 7 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 4 8 -1.</_>
        <_>11 12 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 6 -1.</_>
        <_>0 3 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 14 6 3 -1.</_>
        <_>19 14 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 9 10 -1.</_>
        <_>22 11 3 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 3 4 -1.</_>
        <_>17 11 1 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 9 6 6 -1.</_>
        <_>12 11 6 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 23 3 -1.</_>
        <_>3 20 23 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 25 2 -1.</_>
        <_>0 7 25 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 11 4 -1.</_>
        <_>7 6 11 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 12 8 -1.</_>
        <_>10 13 4 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 1 1 12 -1.</_>
        <_>18 7 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 15 9 -1.</_>
        <_>12 14 5 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 16 6 2 -1.</_>
        <_>15 16 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 3 3 9 -1.</_>
        <_>25 3 1 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 2 12 -1.</_>
        <_>18 16 2 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 15 5 6 -1.</_>
        <_>22 18 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 8 2 -1.</_>
        <_>0 0 4 1 2.</_>
        <_>4 1 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 14 4 2 -1.</_>
        <_>1 14 2 1 2.</_>
        <_>3 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 18 24 6 -1.</_>
        <_>2 21 24 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 9 6 -1.</_>
        <_>8 12 9 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 1 2 -1.</_>
        <_>12 8 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 19 6 2 -1.</_>
        <_>6 19 3 1 2.</_>
        <_>9 20 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 6 4 4 -1.</_>
        <_>18 6 2 2 2.</_>
        <_>20 8 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 7 11 2 -1.</_>
        <_>17 8 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 10 9 -1.</_>
        <_>10 10 5 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 3 3 -1.</_>
        <_>23 15 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 4 2 -1.</_>
        <_>1 16 2 1 2.</_>
        <_>3 17 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 7 2 15 -1.</_>
        <_>26 12 2 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 22 3 2 -1.</_>
        <_>2 23 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 5 4 9 -1.</_>
        <_>14 8 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 12 12 -1.</_>
        <_>10 7 12 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 18 5 -1.</_>
        <_>9 9 6 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 12 10 -1.</_>
        <_>15 0 4 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 11 24 3 -1.</_>
        <_>15 11 12 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 14 2 4 -1.</_>
        <_>26 14 1 2 2.</_>
        <_>27 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 4 10 -1.</_>
        <_>6 8 2 5 2.</_>
        <_>8 13 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 3 12 -1.</_>
        <_>9 3 1 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 3 1 -1.</_>
        <_>2 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 4 5 -1.</_>
        <_>9 15 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 17 12 7 -1.</_>
        <_>5 17 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 10 10 -1.</_>
        <_>0 5 5 5 2.</_>
        <_>5 10 5 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 3 7 -1.</_>
        <_>11 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 3 3 -1.</_>
        <_>17 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 11 12 -1.</_>
        <_>17 13 11 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 4 3 -1.</_>
        <_>25 14 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 13 14 -1.</_>
        <_>8 12 13 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 21 7 -1.</_>
        <_>11 9 7 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 6 12 -1.</_>
        <_>0 4 6 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 6 3 -1.</_>
        <_>2 7 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 23 4 1 -1.</_>
        <_>7 23 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 22 14 2 -1.</_>
        <_>6 23 14 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 4 12 -1.</_>
        <_>11 9 4 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 2 6 -1.</_>
        <_>11 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 0 25 18 -1.</_>
        <_>3 9 25 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 17 12 2 -1.</_>
        <_>20 17 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 12 6 9 -1.</_>
        <_>20 12 2 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 10 9 -1.</_>
        <_>10 11 10 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 4 2 -1.</_>
        <_>0 12 2 1 2.</_>
        <_>2 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 16 12 -1.</_>
        <_>11 4 16 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 20 8 2 -1.</_>
        <_>8 20 4 1 2.</_>
        <_>12 21 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 1 15 -1.</_>
        <_>0 14 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 6 22 6 -1.</_>
        <_>17 6 11 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 3 7 -1.</_>
        <_>2 5 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 15 2 2 -1.</_>
        <_>1 15 1 1 2.</_>
        <_>2 16 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 22 14 1 -1.</_>
        <_>14 22 7 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 12 7 -1.</_>
        <_>15 15 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 22 18 2 -1.</_>
        <_>16 22 9 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 11 2 2 -1.</_>
        <_>6 12 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 5 4 -1.</_>
        <_>4 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 13 12 5 -1.</_>
        <_>19 13 4 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 1 5 16 -1.</_>
        <_>4 9 5 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 7 16 -1.</_>
        <_>0 8 7 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 1 14 -1.</_>
        <_>0 7 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 2 2 -1.</_>
        <_>2 13 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 11 14 12 -1.</_>
        <_>15 11 7 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 11 4 5 -1.</_>
        <_>11 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 6 7 -1.</_>
        <_>12 7 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 7 1 6 -1.</_>
        <_>19 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 13 2 -1.</_>
        <_>9 9 13 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 3 2 -1.</_>
        <_>17 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 8 2 -1.</_>
        <_>21 15 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 11 8 4 -1.</_>
        <_>16 11 4 2 2.</_>
        <_>20 13 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 12 20 12 -1.</_>
        <_>14 12 10 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 6 9 -1.</_>
        <_>0 14 6 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 14 3 -1.</_>
        <_>4 19 14 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 2 4 -1.</_>
        <_>0 8 1 2 2.</_>
        <_>1 10 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 4 4 -1.</_>
        <_>5 14 2 2 2.</_>
        <_>7 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 5 6 3 -1.</_>
        <_>2 6 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 10 6 4 -1.</_>
        <_>25 10 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 15 6 4 -1.</_>
        <_>23 15 2 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 7 3 -1.</_>
        <_>10 5 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 3 11 -1.</_>
        <_>1 13 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 17 3 1 -1.</_>
        <_>24 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 17 1 6 -1.</_>
        <_>27 19 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 17 3 1 -1.</_>
        <_>26 17 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 23 12 1 -1.</_>
        <_>21 23 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 3 1 -1.</_>
        <_>1 1 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 6 3 -1.</_>
        <_>13 20 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 12 1 -1.</_>
        <_>6 2 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 0 5 24 -1.</_>
        <_>14 12 5 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 2 10 -1.</_>
        <_>7 13 1 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 4 3 -1.</_>
        <_>6 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 7 2 -1.</_>
        <_>7 1 7 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 22 8 -1.</_>
        <_>11 5 11 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 2 6 -1.</_>
        <_>17 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 2 1 -1.</_>
        <_>20 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 5 3 -1.</_>
        <_>0 1 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 18 20 -1.</_>
        <_>0 4 9 10 2.</_>
        <_>9 14 9 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 6 6 -1.</_>
        <_>21 8 3 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 7 3 6 -1.</_>
        <_>25 7 1 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 4 12 -1.</_>
        <_>14 8 4 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 9 6 -1.</_>
        <_>9 5 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 14 2 -1.</_>
        <_>7 6 7 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 20 6 3 -1.</_>
        <_>17 20 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 1 2 6 -1.</_>
        <_>13 1 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 12 9 10 -1.</_>
        <_>14 12 3 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 16 -1.</_>
        <_>4 0 2 16 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 6 5 -1.</_>
        <_>3 13 2 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 19 18 5 -1.</_>
        <_>13 19 9 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 8 5 16 -1.</_>
        <_>17 16 5 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 22 2 -1.</_>
        <_>1 19 22 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 16 10 -1.</_>
        <_>0 0 8 5 2.</_>
        <_>8 5 8 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 16 3 1 -1.</_>
        <_>3 16 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 3 10 -1.</_>
        <_>19 4 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 2 10 -1.</_>
        <_>12 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 26 6 -1.</_>
        <_>1 5 26 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 21 2 -1.</_>
        <_>3 8 21 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 4 8 12 -1.</_>
        <_>20 4 4 6 2.</_>
        <_>24 10 4 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 10 12 9 -1.</_>
        <_>22 10 6 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 14 10 -1.</_>
        <_>21 3 7 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 9 6 -1.</_>
        <_>8 9 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 8 12 -1.</_>
        <_>19 12 8 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 2 1 9 -1.</_>
        <_>27 5 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 14 2 4 -1.</_>
        <_>10 14 1 2 2.</_>
        <_>11 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 12 6 8 -1.</_>
        <_>19 12 2 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 6 6 2 -1.</_>
        <_>22 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 3 7 -1.</_>
        <_>10 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
