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
      <stageThreshold>-1.18925834</stageThreshold>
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
          <leafValues>-0.156814665 0.582066536</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00374296261</internalNodes>
          <leafValues>0.296371698 -0.419184566</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0725542307</internalNodes>
          <leafValues>0.59157449 -0.172673106</leafValues></_>
        <_>
          <internalNodes>0 -1 15 0.00117670931</internalNodes>
          <leafValues>-0.295692742 0.428343564</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00295460969</internalNodes>
          <leafValues>-0.287740588 0.338577211</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.0546289757</internalNodes>
          <leafValues>0.745707095 -0.126740739</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.000998930191</internalNodes>
          <leafValues>-0.746916413 0.143415958</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00186138717</internalNodes>
          <leafValues>-0.69055146 0.114657</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00129540893</internalNodes>
          <leafValues>0.545208633 -0.155778512</leafValues></_>
        <_>
          <internalNodes>0 -1 21 -0.0310653728</internalNodes>
          <leafValues>0.528630912 -0.154879421</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.000823051785</internalNodes>
          <leafValues>0.385518759 -0.197481126</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.0157789215</internalNodes>
          <leafValues>-0.0751821324 0.825835168</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0541735515</internalNodes>
          <leafValues>0.440833658 -0.180264622</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.0124808457</internalNodes>
          <leafValues>0.356998742 -0.225671828</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>41</maxWeakCount>
      <stageThreshold>-1.01802325</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 26 0.00191097602</internalNodes>
          <leafValues>-0.630683124 0.30090341</leafValues></_>
        <_>
          <internalNodes>0 -1 27 0.00291359378</internalNodes>
          <leafValues>-0.330897331 0.410176814</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.00260531739</internalNodes>
          <leafValues>0.274410456 -0.318387449</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.00121650659</internalNodes>
          <leafValues>-0.188957155 0.447097063</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00900091324</internalNodes>
          <leafValues>0.189510897 -0.40350908</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.00809426419</internalNodes>
          <leafValues>0.331288487 -0.278816372</leafValues></_>
        <_>
          <internalNodes>0 -1 32 0.00155765121</internalNodes>
          <leafValues>-0.155788973 0.542747021</leafValues></_>
        <_>
          <internalNodes>0 -1 33 0.00221845391</internalNodes>
          <leafValues>-0.187901288 0.390931904</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.00437828572</internalNodes>
          <leafValues>-0.881945908 0.130467892</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.0646026134</internalNodes>
          <leafValues>0.39807564 -0.188173071</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.00100937882</internalNodes>
          <leafValues>0.388331294 -0.173749328</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.00321020652</internalNodes>
          <leafValues>0.454426616 -0.156969577</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00302129774</internalNodes>
          <leafValues>0.633021772 -0.108583562</leafValues></_>
        <_>
          <internalNodes>0 -1 39 0.00100544584</internalNodes>
          <leafValues>-0.155582666 0.467292458</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0374413878</internalNodes>
          <leafValues>0.415747672 -0.138510823</leafValues></_>
        <_>
          <internalNodes>0 -1 41 0.00253355294</internalNodes>
          <leafValues>-0.152169123 0.407039404</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0354270041</internalNodes>
          <leafValues>0.586782575 -0.128675997</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.0446855761</internalNodes>
          <leafValues>0.253049493 -0.274610758</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0466276407</internalNodes>
          <leafValues>-0.12970525 0.565372944</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.00286542601</internalNodes>
          <leafValues>-0.20369105 0.311760098</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00133842579</internalNodes>
          <leafValues>0.38634041 -0.166311786</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.00241048611</internalNodes>
          <leafValues>0.276742309 -0.219624981</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.0090564834</internalNodes>
          <leafValues>0.349438727 -0.159145325</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.167681992</internalNodes>
          <leafValues>0.585857928 -0.102923505</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.0313014202</internalNodes>
          <leafValues>0.217836291 -0.261541426</leafValues></_>
        <_>
          <internalNodes>0 -1 51 0.00202865526</internalNodes>
          <leafValues>-0.139163062 0.458783984</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.0017320161</internalNodes>
          <leafValues>0.0849285349 -0.682035267</leafValues></_>
        <_>
          <internalNodes>0 -1 53 0.0633099824</internalNodes>
          <leafValues>-0.0907484666 0.668095827</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00307445158</internalNodes>
          <leafValues>0.312656254 -0.170960844</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.00396942347</internalNodes>
          <leafValues>0.472842664 -0.107647352</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.0207960755</internalNodes>
          <leafValues>0.591712713 -0.0868470818</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00324771972</internalNodes>
          <leafValues>-0.0957086384 0.495633364</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.00731336325</internalNodes>
          <leafValues>0.315528154 -0.153863862</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.00915898383</internalNodes>
          <leafValues>0.182617664 -0.283771396</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.00178305572</internalNodes>
          <leafValues>-0.126252294 0.428714484</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.00179114449</internalNodes>
          <leafValues>-0.821416736 0.0672079548</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0941666663</internalNodes>
          <leafValues>0.534238994 -0.108686522</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.00179377489</internalNodes>
          <leafValues>-0.186881498 0.285493255</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0340834633</internalNodes>
          <leafValues>0.0813721418 -0.694099367</leafValues></_>
        <_>
          <internalNodes>0 -1 63 0.0507689789</internalNodes>
          <leafValues>0.0544120371 -0.834071815</leafValues></_>
        <_>
          <internalNodes>0 -1 64 -0.00414372841</internalNodes>
          <leafValues>0.598498642 -0.101181112</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>69</maxWeakCount>
      <stageThreshold>-1.02501178</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 65 -0.0926316977</internalNodes>
          <leafValues>0.399176955 -0.613762498</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.0110546779</internalNodes>
          <leafValues>-0.203891277 0.426537335</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.00181999546</internalNodes>
          <leafValues>0.213207111 -0.262971103</leafValues></_>
        <_>
          <internalNodes>0 -1 68 0.00549362134</internalNodes>
          <leafValues>-0.0792549774 0.562800765</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00171206729</internalNodes>
          <leafValues>-0.291499585 0.189454466</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.00138079363</internalNodes>
          <leafValues>0.36572057 -0.137936041</leafValues></_>
        <_>
          <internalNodes>0 -1 70 -0.00088284933</internalNodes>
          <leafValues>0.365119308 -0.166856274</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.00251424965</internalNodes>
          <leafValues>-0.579516888 0.118056491</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.0751659423</internalNodes>
          <leafValues>0.642994106 -0.0902116671</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.044678688</internalNodes>
          <leafValues>0.186911061 -0.29641518</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.00289302412</internalNodes>
          <leafValues>-0.653635025 0.0904204249</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.00210388703</internalNodes>
          <leafValues>0.319287688 -0.177829266</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.0629965812</internalNodes>
          <leafValues>-0.597528696 0.0963710397</leafValues></_>
        <_>
          <internalNodes>0 -1 77 0.00151956128</internalNodes>
          <leafValues>-0.108773842 0.490005523</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.000104853396</internalNodes>
          <leafValues>-0.458461702 0.107089043</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.011590614</internalNodes>
          <leafValues>0.333190441 -0.132696286</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.0209634509</internalNodes>
          <leafValues>-0.141069427 0.394828707</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.00155597273</internalNodes>
          <leafValues>-0.672199965 0.0778821632</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00781469233</internalNodes>
          <leafValues>0.637880802 -0.0779696926</leafValues></_>
        <_>
          <internalNodes>0 -1 78 0.000100608486</internalNodes>
          <leafValues>0.122269176 -0.347405821</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.000649148598</internalNodes>
          <leafValues>-0.139495641 0.286000431</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.0137432348</internalNodes>
          <leafValues>0.637338042 -0.064226158</leafValues></_>
        <_>
          <internalNodes>0 -1 85 0.00295345904</internalNodes>
          <leafValues>-0.290263981 0.151483655</leafValues></_>
        <_>
          <internalNodes>0 -1 86 0.00744862063</internalNodes>
          <leafValues>-0.0840349719 0.504572928</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00247978419</internalNodes>
          <leafValues>-0.10913375 0.35109055</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.000772107742</internalNodes>
          <leafValues>0.339174181 -0.123551786</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.000922290725</internalNodes>
          <leafValues>0.487031579 -0.0746598989</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.00116094144</internalNodes>
          <leafValues>-0.151321396 0.242461875</leafValues></_>
        <_>
          <internalNodes>0 -1 91 -0.00109176023</internalNodes>
          <leafValues>-0.660713315 0.0586363599</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.00144478469</internalNodes>
          <leafValues>0.395588219 -0.0964611024</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.0017032933</internalNodes>
          <leafValues>0.156563193 -0.256165922</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.0171089396</internalNodes>
          <leafValues>0.403770626 -0.111344784</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.000119729775</internalNodes>
          <leafValues>0.110728659 -0.356962889</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.00985703059</internalNodes>
          <leafValues>0.22736302 -0.176973552</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.0061184559</internalNodes>
          <leafValues>0.432751119 -0.0984373689</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.0195667222</internalNodes>
          <leafValues>0.692672372 -0.0574090518</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00124286907</internalNodes>
          <leafValues>0.378348559 -0.114189669</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00220346963</internalNodes>
          <leafValues>0.0796642005 -0.45326829</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.0343525708</internalNodes>
          <leafValues>0.416677117 -0.0896455869</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.00219672406</internalNodes>
          <leafValues>0.214722499 -0.18922025</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00127110886</internalNodes>
          <leafValues>0.40914458 -0.0962050557</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.002389309</internalNodes>
          <leafValues>0.338082761 -0.108160712</leafValues></_>
        <_>
          <internalNodes>0 -1 103 -0.00143107888</internalNodes>
          <leafValues>-0.705931723 0.0582912341</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.00121476129</internalNodes>
          <leafValues>0.499549359 -0.0838916227</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.00105331291</internalNodes>
          <leafValues>0.276031375 -0.132506892</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.000220089685</internalNodes>
          <leafValues>-0.387798667 0.0912112445</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.0206822641</internalNodes>
          <leafValues>0.265146583 -0.136329502</leafValues></_>
        <_>
          <internalNodes>0 -1 108 -0.002211618</internalNodes>
          <leafValues>0.168032631 -0.251943052</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0047784904</internalNodes>
          <leafValues>0.398667574 -0.105257951</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.000253866543</internalNodes>
          <leafValues>-0.266889483 0.144150823</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.00156623707</internalNodes>
          <leafValues>0.582083702 -0.0681626573</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.00244296156</internalNodes>
          <leafValues>0.161429107 -0.231784239</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00280268257</internalNodes>
          <leafValues>0.272586346 -0.138673335</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00426871749</internalNodes>
          <leafValues>-0.0857200772 0.362162918</leafValues></_>
        <_>
          <internalNodes>0 -1 115 -0.0024393592</internalNodes>
          <leafValues>-0.494784176 0.0689049959</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0151590277</internalNodes>
          <leafValues>0.654214382 -0.055687651</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.00410200655</internalNodes>
          <leafValues>0.187136084 -0.180303231</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.00128789095</internalNodes>
          <leafValues>-0.206474498 0.191052884</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.322975636</internalNodes>
          <leafValues>0.0516938306 -0.727451444</leafValues></_>
        <_>
          <internalNodes>0 -1 120 -0.026468616</internalNodes>
          <leafValues>-0.480359465 0.0579364672</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.000686700107</internalNodes>
          <leafValues>0.152822316 -0.275318027</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00260076416</internalNodes>
          <leafValues>0.267684579 -0.138514131</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.0440925285</internalNodes>
          <leafValues>-0.0466452017 0.644169092</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.00150561694</internalNodes>
          <leafValues>-0.139170855 0.252620488</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.00621642172</internalNodes>
          <leafValues>0.278679103 -0.119302176</leafValues></_>
        <_>
          <internalNodes>0 -1 126 -0.00749178743</internalNodes>
          <leafValues>0.508872211 -0.0697752088</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.00373082655</internalNodes>
          <leafValues>0.0839570686 -0.402342647</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00963245146</internalNodes>
          <leafValues>-0.0628994405 0.592020988</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.000971084635</internalNodes>
          <leafValues>-0.173606381 0.193011343</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>90</maxWeakCount>
      <stageThreshold>-0.906333923</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 130 0.00430443278</internalNodes>
          <leafValues>-0.599896193 0.0129171154</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.00151506567</internalNodes>
          <leafValues>0.308558613 -0.207438305</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.000226676755</internalNodes>
          <leafValues>-0.469376534 0.101535074</leafValues></_>
        <_>
          <internalNodes>0 -1 132 0.000229420111</internalNodes>
          <leafValues>0.149681598 -0.537002265</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.00253670383</internalNodes>
          <leafValues>0.53662163 -0.0922508016</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.0057913065</internalNodes>
          <leafValues>0.238800004 -0.192066595</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.00128598209</internalNodes>
          <leafValues>-0.658860207 0.0748688504</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.0405611023</internalNodes>
          <leafValues>-0.112368733 0.350669473</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.00206145807</internalNodes>
          <leafValues>0.167325884 -0.214008301</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.00167210598</internalNodes>
          <leafValues>0.390813053 -0.0861686617</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.000211206119</internalNodes>
          <leafValues>-0.452107877 0.0690500289</leafValues></_>
        <_>
          <internalNodes>0 -1 140 -0.00251936074</internalNodes>
          <leafValues>0.270690799 -0.122865289</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0264116563</internalNodes>
          <leafValues>-0.0819276273 0.413778245</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.0115068434</internalNodes>
          <leafValues>0.109722413 -0.359526098</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.00114500965</internalNodes>
          <leafValues>0.339515924 -0.160483062</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.0126478188</internalNodes>
          <leafValues>0.291941732 -0.130783007</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00354812061</internalNodes>
          <leafValues>0.347430646 -0.0957599953</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.000133187103</internalNodes>
          <leafValues>-0.399059087 0.0912653953</leafValues></_>
        <_>
          <internalNodes>0 -1 147 -0.00513942633</internalNodes>
          <leafValues>-0.546778023 0.0564030446</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.000702049467</internalNodes>
          <leafValues>0.317438066 -0.114657462</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00164774491</internalNodes>
          <leafValues>0.275662392 -0.11408183</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.000393675611</internalNodes>
          <leafValues>0.243866682 -0.142749697</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.00189115223</internalNodes>
          <leafValues>0.450436085 -0.0699535608</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.000121910736</internalNodes>
          <leafValues>-0.328739882 0.103916727</leafValues></_>
        <_>
          <internalNodes>0 -1 153 0.000406387349</internalNodes>
          <leafValues>-0.182189122 0.191796675</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00504294876</internalNodes>
          <leafValues>0.502104104 -0.0718779936</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.0726800412</internalNodes>
          <leafValues>0.352537602 -0.101142593</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.704668045</internalNodes>
          <leafValues>-0.852131605 0.0377991125</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.107373163</internalNodes>
          <leafValues>0.0244191494 -0.94703114</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00155854668</internalNodes>
          <leafValues>0.216077238 -0.146307573</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.000283518515</internalNodes>
          <leafValues>0.0783900693 -0.410630316</leafValues></_>
        <_>
          <internalNodes>0 -1 160 0.00180747535</internalNodes>
          <leafValues>-0.0682856143 0.471404046</leafValues></_>
        <_>
          <internalNodes>0 -1 81 0.00185043353</internalNodes>
          <leafValues>0.0631671846 -0.506786942</leafValues></_>
        <_>
          <internalNodes>0 -1 161 -0.00252292724</internalNodes>
          <leafValues>0.595606446 -0.0556126796</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.000439336</internalNodes>
          <leafValues>0.201487094 -0.14694567</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.000268362463</internalNodes>
          <leafValues>-0.342194647 0.0906597301</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.00337207154</internalNodes>
          <leafValues>0.34431383 -0.0929026157</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.00450817496</internalNodes>
          <leafValues>-0.0688913539 0.409795821</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0923843682</internalNodes>
          <leafValues>0.451716036 -0.0678852648</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.00808249786</internalNodes>
          <leafValues>0.212193102 -0.148213401</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00101340679</internalNodes>
          <leafValues>-0.195552513 0.216792122</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.00918491557</internalNodes>
          <leafValues>-0.0514192916 0.614539087</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.00132153218</internalNodes>
          <leafValues>-0.181899741 0.170772731</leafValues></_>
        <_>
          <internalNodes>0 -1 170 0.000308250543</internalNodes>
          <leafValues>-0.128879383 0.249254912</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00253223069</internalNodes>
          <leafValues>-0.515809298 0.0637190938</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.00719746202</internalNodes>
          <leafValues>0.251145542 -0.129578575</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.0214543566</internalNodes>
          <leafValues>0.486440361 -0.0559608266</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.0484541729</internalNodes>
          <leafValues>0.0866897553 -0.364909559</leafValues></_>
        <_>
          <internalNodes>0 -1 173 0.000988740008</internalNodes>
          <leafValues>-0.136950403 0.202840403</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.000486799574</internalNodes>
          <leafValues>-0.384807527 0.0801118687</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00189558393</internalNodes>
          <leafValues>0.376821905 -0.0855343491</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.00218355609</internalNodes>
          <leafValues>0.365603209 -0.0758948848</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.0311380364</internalNodes>
          <leafValues>0.118015707 -0.272934198</leafValues></_>
        <_>
          <internalNodes>0 -1 44 0.0841683149</internalNodes>
          <leafValues>-0.0498198681 0.607277453</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.000879748841</internalNodes>
          <leafValues>-0.100782946 0.291137069</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.199316978</internalNodes>
          <leafValues>0.920526266 -0.0301441066</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.0681023151</internalNodes>
          <leafValues>-0.70746547 0.0522848032</leafValues></_>
        <_>
          <internalNodes>0 -1 182 0.000267280964</internalNodes>
          <leafValues>0.0550732389 -0.463635236</leafValues></_>
        <_>
          <internalNodes>0 -1 183 -0.000313154655</internalNodes>
          <leafValues>0.143069625 -0.186743811</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.0214448124</internalNodes>
          <leafValues>0.267314881 -0.118099637</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.000989867607</internalNodes>
          <leafValues>-0.114705443 0.235281274</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.000440027972</internalNodes>
          <leafValues>-0.552139103 0.0493758842</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.00286867842</internalNodes>
          <leafValues>-0.110011645 0.25162518</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.00601128861</internalNodes>
          <leafValues>-0.67415297 0.0426113419</leafValues></_>
        <_>
          <internalNodes>0 -1 189 -0.000866326271</internalNodes>
          <leafValues>0.226575807 -0.117636211</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00830771774</internalNodes>
          <leafValues>0.321349025 -0.0800082088</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.0111595988</internalNodes>
          <leafValues>0.561439991 -0.0432211459</leafValues></_>
        <_>
          <internalNodes>0 -1 192 0.000383423059</internalNodes>
          <leafValues>-0.261309266 0.108752355</leafValues></_>
        <_>
          <internalNodes>0 -1 193 0.00116561353</internalNodes>
          <leafValues>-0.124349028 0.226419032</leafValues></_>
        <_>
          <internalNodes>0 -1 194 0.0954874754</internalNodes>
          <leafValues>0.0947847664 -0.278829724</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.000293186225</internalNodes>
          <leafValues>-0.418195099 0.0639439151</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.00973698869</internalNodes>
          <leafValues>0.533275306 -0.0504793189</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.00686966814</internalNodes>
          <leafValues>0.23021403 -0.11046198</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.0112608327</internalNodes>
          <leafValues>-0.738991261 0.0358818658</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.000384898623</internalNodes>
          <leafValues>0.150335878 -0.174988046</leafValues></_>
        <_>
          <internalNodes>0 -1 199 0.00163476705</internalNodes>
          <leafValues>-0.0905205831 0.308441371</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.000587022805</internalNodes>
          <leafValues>0.121586971 -0.223352969</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.00563538959</internalNodes>
          <leafValues>-0.0539098084 0.563322127</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.018368708</internalNodes>
          <leafValues>0.506918013 -0.0562564693</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.000364129897</internalNodes>
          <leafValues>-0.347261667 0.0922712535</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.00232315203</internalNodes>
          <leafValues>-0.476428032 0.0517526455</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.00289579248</internalNodes>
          <leafValues>-0.0725052357 0.398899972</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.00512942206</internalNodes>
          <leafValues>0.171752557 -0.160145491</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.000126391329</internalNodes>
          <leafValues>0.0937396809 -0.280392736</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -8.78949595e-06</internalNodes>
          <leafValues>0.132930011 -0.196616977</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.00419759471</internalNodes>
          <leafValues>0.397531599 -0.0640223622</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0147072067</internalNodes>
          <leafValues>0.512537539 -0.044304125</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.000956524513</internalNodes>
          <leafValues>0.223337576 -0.125827432</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.00231656269</internalNodes>
          <leafValues>-0.165327922 0.159711346</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.000954675721</internalNodes>
          <leafValues>0.301251024 -0.116741545</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>113</maxWeakCount>
      <stageThreshold>-0.905847847</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 213 -0.071655035</internalNodes>
          <leafValues>0.129239231 -0.528289616</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.0550557822</internalNodes>
          <leafValues>-0.170613021 0.378376096</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.055050198</internalNodes>
          <leafValues>-0.0816774145 0.469350517</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.361469984</internalNodes>
          <leafValues>0.0375811309 -0.862829268</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -9.80418845e-05</internalNodes>
          <leafValues>-0.357393503 0.0956932083</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.00203966117</internalNodes>
          <leafValues>0.478801221 -0.0832068622</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.00025515072</internalNodes>
          <leafValues>-0.33636874 0.107348971</leafValues></_>
        <_>
          <internalNodes>0 -1 220 -0.113994285</internalNodes>
          <leafValues>0.202662155 -0.182160407</leafValues></_>
        <_>
          <internalNodes>0 -1 221 0.00255753286</internalNodes>
          <leafValues>-0.0659575611 0.410155773</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.00463861646</internalNodes>
          <leafValues>-0.0634571686 0.437646836</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.00202764291</internalNodes>
          <leafValues>0.0531430617 -0.538637578</leafValues></_>
        <_>
          <internalNodes>0 -1 224 0.00270888326</internalNodes>
          <leafValues>-0.0849491358 0.418138117</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.00199447921</internalNodes>
          <leafValues>0.0681207478 -0.563496947</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00325412792</internalNodes>
          <leafValues>0.11645557 -0.232586443</leafValues></_>
        <_>
          <internalNodes>0 -1 227 -0.0592545271</internalNodes>
          <leafValues>-0.392626911 0.103047751</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00572625082</internalNodes>
          <leafValues>0.36557731 -0.0728833377</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.000238000765</internalNodes>
          <leafValues>0.12756677 -0.221317306</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00262679579</internalNodes>
          <leafValues>0.209645674 -0.128817603</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00982206594</internalNodes>
          <leafValues>0.203170642 -0.133103445</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0270396918</internalNodes>
          <leafValues>0.0626372695 -0.445923358</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.0109905824</internalNodes>
          <leafValues>-0.051064413 0.631702602</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.00434978306</internalNodes>
          <leafValues>0.0494387373 -0.636039138</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.000994734233</internalNodes>
          <leafValues>0.24329187 -0.114661135</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.0421526879</internalNodes>
          <leafValues>0.530531645 -0.0526280813</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.000102590639</internalNodes>
          <leafValues>-0.342810363 0.0750607997</leafValues></_>
        <_>
          <internalNodes>0 -1 238 -0.0110420939</internalNodes>
          <leafValues>0.109805919 -0.256987542</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.00101696211</internalNodes>
          <leafValues>0.313596576 -0.0777673945</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.00312252506</internalNodes>
          <leafValues>0.364806056 -0.0675265566</leafValues></_>
        <_>
          <internalNodes>0 -1 152 0.000109410023</internalNodes>
          <leafValues>0.082992658 -0.293530971</leafValues></_>
        <_>
          <internalNodes>0 -1 241 0.0116020748</internalNodes>
          <leafValues>-0.0623226799 0.443014205</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.000225698052</internalNodes>
          <leafValues>-0.22292766 0.107967466</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.0906062722</internalNodes>
          <leafValues>0.0266965404 -0.796047151</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.000355437369</internalNodes>
          <leafValues>-0.116619498 0.182816997</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.00168386102</internalNodes>
          <leafValues>0.0789460167 -0.313188106</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0259688273</internalNodes>
          <leafValues>-0.143198609 0.176802546</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.00409024814</internalNodes>
          <leafValues>0.162211478 -0.188546389</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00438096793</internalNodes>
          <leafValues>-0.126332387 0.188075393</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.00923096575</internalNodes>
          <leafValues>-0.0473629236 0.463367313</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.000432080531</internalNodes>
          <leafValues>0.0708562359 -0.361088008</leafValues></_>
        <_>
          <internalNodes>0 -1 250 -0.00527142314</internalNodes>
          <leafValues>0.268687695 -0.0996904075</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.00106307678</internalNodes>
          <leafValues>0.344710827 -0.065251641</leafValues></_>
        <_>
          <internalNodes>0 -1 237 9.75320072e-05</internalNodes>
          <leafValues>0.0847508833 -0.279062182</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.00337653863</internalNodes>
          <leafValues>-0.0533186011 0.427159488</leafValues></_>
        <_>
          <internalNodes>0 -1 253 -0.00971926283</internalNodes>
          <leafValues>0.0962329879 -0.239889532</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.000767489895</internalNodes>
          <leafValues>0.106663838 -0.210664809</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.0331533812</internalNodes>
          <leafValues>-0.451245517 0.0672523677</leafValues></_>
        <_>
          <internalNodes>0 -1 256 0.002640408</internalNodes>
          <leafValues>-0.120671704 0.222618178</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.0100911967</internalNodes>
          <leafValues>0.36472553 -0.0638915896</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.000126046332</internalNodes>
          <leafValues>0.0864103734 -0.295448005</leafValues></_>
        <_>
          <internalNodes>0 -1 259 -0.000411926652</internalNodes>
          <leafValues>0.11104992 -0.191457614</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00106982468</internalNodes>
          <leafValues>-0.0939636678 0.276115835</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00045770104</internalNodes>
          <leafValues>0.20176813 -0.114850879</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.00248191878</internalNodes>
          <leafValues>0.0458894968 -0.436780721</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.000276488514</internalNodes>
          <leafValues>0.0536508225 -0.370795965</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.00220362796</internalNodes>
          <leafValues>0.479208976 -0.0463840701</leafValues></_>
        <_>
          <internalNodes>0 -1 264 -0.229965761</internalNodes>
          <leafValues>-0.563903391 0.0404747576</leafValues></_>
        <_>
          <internalNodes>0 -1 265 0.000565580558</internalNodes>
          <leafValues>-0.0974735841 0.220519692</leafValues></_>
        <_>
          <internalNodes>0 -1 266 -0.0565426126</internalNodes>
          <leafValues>0.310060352 -0.0696983859</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.00107751368</internalNodes>
          <leafValues>0.241735592 -0.0981792212</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.015699219</internalNodes>
          <leafValues>0.571950078 -0.0385787562</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.000294376398</internalNodes>
          <leafValues>-0.346093595 0.0743936673</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.00111397938</internalNodes>
          <leafValues>0.355168492 -0.0730356053</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.0194478445</internalNodes>
          <leafValues>-0.267664969 0.0808551311</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.00178479287</internalNodes>
          <leafValues>0.158090189 -0.163683519</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.00213417225</internalNodes>
          <leafValues>0.354672521 -0.0633104295</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.00231251959</internalNodes>
          <leafValues>-0.100893885 0.219479576</leafValues></_>
        <_>
          <internalNodes>0 -1 258 -0.000115916642</internalNodes>
          <leafValues>-0.245546013 0.0881128237</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.00143448915</internalNodes>
          <leafValues>0.256328821 -0.0839590877</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.00566993095</internalNodes>
          <leafValues>0.0506263562 -0.447170883</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00150772324</internalNodes>
          <leafValues>-0.105202354 0.242888778</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.000500255148</internalNodes>
          <leafValues>0.160241067 -0.129934326</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.0936354175</internalNodes>
          <leafValues>0.0340632908 -0.617406607</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.00244770409</internalNodes>
          <leafValues>-0.0760005116 0.274982363</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00166775193</internalNodes>
          <leafValues>-0.454602987 0.0490789711</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0425860658</internalNodes>
          <leafValues>-0.454146385 0.0415375978</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.00162358908</internalNodes>
          <leafValues>-0.139170736 0.163555741</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.0201104041</internalNodes>
          <leafValues>-0.40419814 0.059119679</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.00227164803</internalNodes>
          <leafValues>0.0597725622 -0.325102508</leafValues></_>
        <_>
          <internalNodes>0 -1 284 0.00097598962</internalNodes>
          <leafValues>-0.070936799 0.282669753</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.000349811307</internalNodes>
          <leafValues>-0.11968939 0.191296309</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.000235563552</internalNodes>
          <leafValues>0.0877023861 -0.243031725</leafValues></_>
        <_>
          <internalNodes>0 -1 286 0.101120919</internalNodes>
          <leafValues>0.0320558324 -0.602764785</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.00362060079</internalNodes>
          <leafValues>-0.0600173995 0.410218477</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.000452809792</internalNodes>
          <leafValues>0.0854031891 -0.300573409</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.00142752472</internalNodes>
          <leafValues>0.40827173 -0.0484685376</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.0163773373</internalNodes>
          <leafValues>0.0318514146 -0.652727664</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.000568742515</internalNodes>
          <leafValues>-0.183294266 0.119182222</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.00103244116</internalNodes>
          <leafValues>-0.0688893795 0.43080157</leafValues></_>
        <_>
          <internalNodes>0 -1 292 0.0470656827</internalNodes>
          <leafValues>-0.0320824608 0.579754353</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.0311304964</internalNodes>
          <leafValues>0.389000058 -0.0523730852</leafValues></_>
        <_>
          <internalNodes>0 -1 55 -0.0105698761</internalNodes>
          <leafValues>0.454232067 -0.0511304997</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.000463349861</internalNodes>
          <leafValues>-0.17796649 0.109762363</leafValues></_>
        <_>
          <internalNodes>0 -1 294 -0.0026041707</internalNodes>
          <leafValues>0.266074747 -0.0887953341</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0491258875</internalNodes>
          <leafValues>-0.300259441 0.0745458826</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.0014843191</internalNodes>
          <leafValues>-0.268508375 0.0775108933</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.0725364313</internalNodes>
          <leafValues>0.673246801 -0.0328423567</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.0116147604</internalNodes>
          <leafValues>0.344081402 -0.0545505211</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.00581849413</internalNodes>
          <leafValues>0.206742674 -0.109457716</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.00355841802</internalNodes>
          <leafValues>0.0400086492 -0.486753434</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.142074957</internalNodes>
          <leafValues>-0.89466244 0.0202478897</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00682195788</internalNodes>
          <leafValues>0.231708676 -0.0842639208</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.0208772682</internalNodes>
          <leafValues>0.325532258 -0.060314063</leafValues></_>
        <_>
          <internalNodes>0 -1 304 -0.0061284313</internalNodes>
          <leafValues>0.305517495 -0.0623058192</leafValues></_>
        <_>
          <internalNodes>0 -1 305 0.000766107114</internalNodes>
          <leafValues>-0.156359971 0.130286336</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.00750709791</internalNodes>
          <leafValues>0.173993513 -0.129390121</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.000403012731</internalNodes>
          <leafValues>-0.345477015 0.0719379783</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.0198497772</internalNodes>
          <leafValues>-0.0683563277 0.317930192</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.00452705007</internalNodes>
          <leafValues>0.302398026 -0.0687470362</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.000408813474</internalNodes>
          <leafValues>0.105080254 -0.207729444</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.000377603516</internalNodes>
          <leafValues>-0.188501626 0.126361921</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.00185766281</internalNodes>
          <leafValues>0.212991506 -0.112296648</leafValues></_>
        <_>
          <internalNodes>0 -1 311 0.00570112467</internalNodes>
          <leafValues>0.0358830467 -0.596266031</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.0269772224</internalNodes>
          <leafValues>0.325295359 -0.069267422</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>120</maxWeakCount>
      <stageThreshold>-0.609492302</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 313 -0.153755546</internalNodes>
          <leafValues>0.382488489 -0.265907556</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.00504969899</internalNodes>
          <leafValues>0.207837224 -0.169343159</leafValues></_>
        <_>
          <internalNodes>0 -1 315 -0.00242539449</internalNodes>
          <leafValues>0.258628428 -0.119703867</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.0012947123</internalNodes>
          <leafValues>-0.133074433 0.279818147</leafValues></_>
        <_>
          <internalNodes>0 -1 317 -0.00676761288</internalNodes>
          <leafValues>0.359797359 -0.0928691477</leafValues></_>
        <_>
          <internalNodes>0 -1 318 0.00150314765</internalNodes>
          <leafValues>-0.118066333 0.217602238</leafValues></_>
        <_>
          <internalNodes>0 -1 319 0.000420057564</internalNodes>
          <leafValues>0.0961349159 -0.282750726</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.00201972714</internalNodes>
          <leafValues>0.0643173009 -0.525427759</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.020427607</internalNodes>
          <leafValues>-0.0643140599 0.530583918</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -9.26738358e-05</internalNodes>
          <leafValues>0.18980737 -0.154476866</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.0364604369</internalNodes>
          <leafValues>0.235016122 -0.119817801</leafValues></_>
        <_>
          <internalNodes>0 -1 323 -0.00176483742</internalNodes>
          <leafValues>0.407239199 -0.0735949799</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.00187130214</internalNodes>
          <leafValues>0.12324851 -0.232889995</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.0290783048</internalNodes>
          <leafValues>-0.0739736333 0.449167818</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.0227343924</internalNodes>
          <leafValues>0.0441667624 -0.622784615</leafValues></_>
        <_>
          <internalNodes>0 -1 326 -0.0129801976</internalNodes>
          <leafValues>0.309596181 -0.0880826637</leafValues></_>
        <_>
          <internalNodes>0 -1 327 0.0248982031</internalNodes>
          <leafValues>0.0528289527 -0.559706032</leafValues></_>
        <_>
          <internalNodes>0 -1 328 -0.00104175194</internalNodes>
          <leafValues>0.206137866 -0.128904462</leafValues></_>
        <_>
          <internalNodes>0 -1 329 0.00114281359</internalNodes>
          <leafValues>-0.105431296 0.222621158</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.122291043</internalNodes>
          <leafValues>0.0362172164 -0.68614459</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.000364605279</internalNodes>
          <leafValues>0.050260026 -0.413983166</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.0132077709</internalNodes>
          <leafValues>-0.0438951552 0.605305016</leafValues></_>
        <_>
          <internalNodes>0 -1 331 -0.00502509763</internalNodes>
          <leafValues>0.209488466 -0.151051223</leafValues></_>
        <_>
          <internalNodes>0 -1 332 -0.00932653807</internalNodes>
          <leafValues>-0.157714173 0.167761177</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.0751184076</internalNodes>
          <leafValues>0.304915249 -0.0851869956</leafValues></_>
        <_>
          <internalNodes>0 -1 334 -0.00133669679</internalNodes>
          <leafValues>0.165270656 -0.17270869</leafValues></_>
        <_>
          <internalNodes>0 -1 335 8.29351266e-05</internalNodes>
          <leafValues>0.0917490497 -0.267359257</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.435057491</internalNodes>
          <leafValues>-0.0499006435 0.464684933</leafValues></_>
        <_>
          <internalNodes>0 -1 337 -0.0396386087</internalNodes>
          <leafValues>-0.38198781 0.0640616342</leafValues></_>
        <_>
          <internalNodes>0 -1 338 -0.00156079349</internalNodes>
          <leafValues>0.26906088 -0.0879250094</leafValues></_>
        <_>
          <internalNodes>0 -1 339 0.000186459438</internalNodes>
          <leafValues>0.0671970621 -0.345908552</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.57270813</internalNodes>
          <leafValues>-0.861722231 0.0274694748</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.0303775035</internalNodes>
          <leafValues>-0.035530176 0.810434461</leafValues></_>
        <_>
          <internalNodes>0 -1 342 0.114187479</internalNodes>
          <leafValues>0.0360356867 -0.716192663</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.0022736555</internalNodes>
          <leafValues>0.0666183904 -0.314520538</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.0126832528</internalNodes>
          <leafValues>-0.316500783 0.07227844</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.00296677416</internalNodes>
          <leafValues>0.29320401 -0.0788023621</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.00187194929</internalNodes>
          <leafValues>0.287079602 -0.07912343</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.00442000385</internalNodes>
          <leafValues>-0.763289511 0.028107889</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.090330191</internalNodes>
          <leafValues>0.0231802221 -0.725142896</leafValues></_>
        <_>
          <internalNodes>0 -1 347 -0.00358162075</internalNodes>
          <leafValues>0.269749165 -0.0825499073</leafValues></_>
        <_>
          <internalNodes>0 -1 348 0.00666250475</internalNodes>
          <leafValues>0.069744505 -0.316263109</leafValues></_>
        <_>
          <internalNodes>0 -1 349 -0.0562423989</internalNodes>
          <leafValues>0.327096015 -0.0644261837</leafValues></_>
        <_>
          <internalNodes>0 -1 350 -0.00155477528</internalNodes>
          <leafValues>0.272946328 -0.0810596198</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.00205774</internalNodes>
          <leafValues>0.206475973 -0.108373128</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00160208996</internalNodes>
          <leafValues>-0.386675447 0.0575358234</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.00249028252</internalNodes>
          <leafValues>-0.0695669129 0.331817359</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00101084809</internalNodes>
          <leafValues>0.182130978 -0.135874182</leafValues></_>
        <_>
          <internalNodes>0 -1 320 -0.00329034822</internalNodes>
          <leafValues>-0.657732666 0.034418758</leafValues></_>
        <_>
          <internalNodes>0 -1 353 0.00296682701</internalNodes>
          <leafValues>-0.100358345 0.215869576</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.00136212772</internalNodes>
          <leafValues>-0.182796434 0.114480972</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.116353989</internalNodes>
          <leafValues>0.258138508 -0.0799467266</leafValues></_>
        <_>
          <internalNodes>0 -1 356 0.146104738</internalNodes>
          <leafValues>-0.0247903503 0.828258157</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.00363907753</internalNodes>
          <leafValues>-0.0937878639 0.230883896</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.000392511836</internalNodes>
          <leafValues>-0.0974004939 0.262170047</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.000123028745</internalNodes>
          <leafValues>-0.276840657 0.073486276</leafValues></_>
        <_>
          <internalNodes>0 -1 36 0.00296493829</internalNodes>
          <leafValues>-0.0928574875 0.215362445</leafValues></_>
        <_>
          <internalNodes>0 -1 359 -0.000430661632</internalNodes>
          <leafValues>0.175957516 -0.122864492</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.0416195616</internalNodes>
          <leafValues>0.534013927 -0.0339021906</leafValues></_>
        <_>
          <internalNodes>0 -1 361 -0.000227759665</internalNodes>
          <leafValues>0.244264245 -0.0775605366</leafValues></_>
        <_>
          <internalNodes>0 -1 362 0.00364668947</internalNodes>
          <leafValues>0.0444832928 -0.464801252</leafValues></_>
        <_>
          <internalNodes>0 -1 363 0.0362348631</internalNodes>
          <leafValues>0.0360072814 -0.5539518</leafValues></_>
        <_>
          <internalNodes>0 -1 364 0.00745441671</internalNodes>
          <leafValues>-0.0385516658 0.590301335</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.00540968357</internalNodes>
          <leafValues>-0.208436474 0.0976693258</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.0361060016</internalNodes>
          <leafValues>-0.824086845 0.0240936279</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.000948192552</internalNodes>
          <leafValues>-0.162659183 0.129124507</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.00397672877</internalNodes>
          <leafValues>-0.0756617263 0.291469961</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.0304248221</internalNodes>
          <leafValues>-0.42066583 0.049116686</leafValues></_>
        <_>
          <internalNodes>0 -1 370 0.000510916754</internalNodes>
          <leafValues>0.0649732575 -0.311835915</leafValues></_>
        <_>
          <internalNodes>0 -1 371 0.000247106043</internalNodes>
          <leafValues>0.0626838207 -0.29301399</leafValues></_>
        <_>
          <internalNodes>0 -1 372 0.000168900762</internalNodes>
          <leafValues>-0.124460593 0.161377013</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0725466385</internalNodes>
          <leafValues>-0.326705992 0.0570359267</leafValues></_>
        <_>
          <internalNodes>0 -1 373 0.0400103852</internalNodes>
          <leafValues>0.104654334 -0.228882536</leafValues></_>
        <_>
          <internalNodes>0 -1 374 0.00150786282</internalNodes>
          <leafValues>-0.110119455 0.213981658</leafValues></_>
        <_>
          <internalNodes>0 -1 375 0.00123739056</internalNodes>
          <leafValues>-0.0436467417 0.480702311</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.00209909026</internalNodes>
          <leafValues>0.0339753553 -0.673156083</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00472197495</internalNodes>
          <leafValues>-0.0753222927 0.286650658</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.0239263345</internalNodes>
          <leafValues>0.563929617 -0.0423745066</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.031054832</internalNodes>
          <leafValues>-0.42656678 0.0477970392</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0778979585</internalNodes>
          <leafValues>0.595019996 -0.0458737612</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.00162259722</internalNodes>
          <leafValues>0.0608476214 -0.352296203</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.000561544555</internalNodes>
          <leafValues>-0.0923961177 0.216544554</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.0473013967</internalNodes>
          <leafValues>0.421455175 -0.0434297062</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.00118403917</internalNodes>
          <leafValues>-0.0575889274 0.332179189</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.000889237737</internalNodes>
          <leafValues>0.191211745 -0.108523376</leafValues></_>
        <_>
          <internalNodes>0 -1 381 -0.000455335889</internalNodes>
          <leafValues>0.107815363 -0.205527857</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.100360498</internalNodes>
          <leafValues>-0.305698395 0.0764096305</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.00373058487</internalNodes>
          <leafValues>-0.103001237 0.20405665</leafValues></_>
        <_>
          <internalNodes>0 -1 384 -0.0197029691</internalNodes>
          <leafValues>0.140281364 -0.156159207</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.0055191908</internalNodes>
          <leafValues>0.260568827 -0.0971497223</leafValues></_>
        <_>
          <internalNodes>0 -1 386 -0.026289843</internalNodes>
          <leafValues>-0.62634027 0.0317685641</leafValues></_>
        <_>
          <internalNodes>0 -1 330 -0.0430434868</internalNodes>
          <leafValues>-0.224983051 0.0861774087</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.259784073</internalNodes>
          <leafValues>0.460687429 -0.0492317267</leafValues></_>
        <_>
          <internalNodes>0 -1 388 -0.00056063151</internalNodes>
          <leafValues>0.204100594 -0.0978190377</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0747210532</internalNodes>
          <leafValues>0.0553500615 -0.3947106</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.00634818431</internalNodes>
          <leafValues>0.0417082012 -0.457310498</leafValues></_>
        <_>
          <internalNodes>0 -1 391 0.000878419552</internalNodes>
          <leafValues>-0.0620879568 0.360115051</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.016912654</internalNodes>
          <leafValues>-0.0418768898 0.473143399</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.0222652834</internalNodes>
          <leafValues>-0.38613379 0.0527880862</leafValues></_>
        <_>
          <internalNodes>0 -1 154 0.0032924572</internalNodes>
          <leafValues>-0.0548780784 0.360649586</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.000638559228</internalNodes>
          <leafValues>0.114173882 -0.170898229</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.000781790179</internalNodes>
          <leafValues>0.326451659 -0.0652625486</leafValues></_>
        <_>
          <internalNodes>0 -1 394 -0.0712295324</internalNodes>
          <leafValues>0.19006528 -0.126818955</leafValues></_>
        <_>
          <internalNodes>0 -1 395 0.000114653536</internalNodes>
          <leafValues>0.0834505036 -0.259936363</leafValues></_>
        <_>
          <internalNodes>0 -1 396 -0.00494063459</internalNodes>
          <leafValues>-0.446663141 0.0445855781</leafValues></_>
        <_>
          <internalNodes>0 -1 397 0.000787120545</internalNodes>
          <leafValues>-0.0813675299 0.272765487</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.173065037</internalNodes>
          <leafValues>-0.422445357 0.0443626568</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.0991186947</internalNodes>
          <leafValues>-0.0258069132 0.938735306</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.000179815965</internalNodes>
          <leafValues>0.134627059 -0.152086705</leafValues></_>
        <_>
          <internalNodes>0 -1 401 0.00132150925</internalNodes>
          <leafValues>-0.0791947022 0.229815945</leafValues></_>
        <_>
          <internalNodes>0 -1 402 0.0052660238</internalNodes>
          <leafValues>0.0729137659 -0.254314512</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.00157855276</internalNodes>
          <leafValues>-0.0541849583 0.344313592</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.00364229432</internalNodes>
          <leafValues>-0.460774451 0.0429499932</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.00218375539</internalNodes>
          <leafValues>0.171380371 -0.114039943</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.0024265165</internalNodes>
          <leafValues>-0.0768585131 0.266569704</leafValues></_>
        <_>
          <internalNodes>0 -1 407 -0.00805665087</internalNodes>
          <leafValues>-0.811567545 0.0245328899</leafValues></_>
        <_>
          <internalNodes>0 -1 408 0.000490538077</internalNodes>
          <leafValues>-0.138932049 0.136637509</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.0103359567</internalNodes>
          <leafValues>-0.0530874208 0.392840177</leafValues></_>
        <_>
          <internalNodes>0 -1 410 -0.00439057779</internalNodes>
          <leafValues>0.137027398 -0.179327369</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.0344834849</internalNodes>
          <leafValues>0.490752727 -0.0481921174</leafValues></_>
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
        <_>6 15 5 4 -1.</_>
        <_>6 17 5 2 2.</_>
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
        <_>0 7 27 9 -1.</_>
        <_>0 10 27 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 12 2 6 -1.</_>
        <_>15 15 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 18 4 6 -1.</_>
        <_>13 20 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 21 7 2 -1.</_>
        <_>11 22 7 1 2.</_>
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
        <_>9 3 7 9 -1.</_>
        <_>9 6 7 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 17 8 2 -1.</_>
        <_>20 17 4 2 2.</_>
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
        <_>0 4 27 7 -1.</_>
        <_>9 4 9 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 27 3 -1.</_>
        <_>9 4 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 3 8 -1.</_>
        <_>9 20 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 15 3 6 -1.</_>
        <_>12 18 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 11 9 6 -1.</_>
        <_>21 11 3 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 10 18 6 -1.</_>
        <_>3 12 18 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 13 12 -1.</_>
        <_>10 6 13 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 2 24 14 -1.</_>
        <_>12 2 8 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 10 2 -1.</_>
        <_>5 10 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 4 3 5 -1.</_>
        <_>13 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 7 9 -1.</_>
        <_>11 5 7 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 6 4 -1.</_>
        <_>3 12 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 19 12 3 -1.</_>
        <_>7 20 12 1 3.</_>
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
        <_>9 4 7 6 -1.</_>
        <_>9 7 7 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 15 12 6 -1.</_>
        <_>10 17 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 18 8 -1.</_>
        <_>7 5 6 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 2 4 -1.</_>
        <_>11 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 6 12 -1.</_>
        <_>11 7 6 4 3.</_>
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
        <_>20 16 8 8 -1.</_>
        <_>20 20 8 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 20 7 3 -1.</_>
        <_>9 21 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 15 9 -1.</_>
        <_>5 8 15 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 10 5 -1.</_>
        <_>9 3 5 5 2.</_>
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
        <_>11 0 8 6 -1.</_>
        <_>11 3 8 3 2.</_>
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
        <_>11 11 1 6 -1.</_>
        <_>11 14 1 3 2.</_>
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
        <_>9 7 9 9 -1.</_>
        <_>9 10 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 18 -1.</_>
        <_>8 2 8 18 3.</_>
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
        <_>6 13 15 8 -1.</_>
        <_>11 13 5 8 3.</_>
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
        <_>25 22 1 2 -1.</_>
        <_>25 23 1 1 2.</_>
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
        <_>5 0 23 6 -1.</_>
        <_>5 2 23 2 3.</_>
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
        <_>12 21 6 3 -1.</_>
        <_>12 22 6 1 3.</_>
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
        <_>4 19 20 3 -1.</_>
        <_>4 20 20 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 14 3 -1.</_>
        <_>21 9 7 3 2.</_>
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
        <_>16 15 3 4 -1.</_>
        <_>16 17 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 16 5 2 -1.</_>
        <_>14 17 5 1 2.</_>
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
        <_>26 9 2 10 -1.</_>
        <_>27 9 1 10 2.</_>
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
        <_>21 10 4 2 -1.</_>
        <_>23 10 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 12 6 -1.</_>
        <_>6 4 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 1 2 -1.</_>
        <_>0 5 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 6 8 -1.</_>
        <_>9 9 6 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 18 21 3 -1.</_>
        <_>6 19 21 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 12 2 -1.</_>
        <_>6 5 12 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 4 4 -1.</_>
        <_>4 13 2 2 2.</_>
        <_>6 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 10 6 -1.</_>
        <_>10 7 10 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 10 4 -1.</_>
        <_>5 15 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 18 1 6 -1.</_>
        <_>21 21 1 3 2.</_>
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
        <_>11 6 6 2 -1.</_>
        <_>13 6 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 14 3 1 -1.</_>
        <_>24 14 1 1 3.</_>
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
        <_>10 9 2 2 -1.</_>
        <_>11 9 1 2 2.</_>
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
        <_>18 2 1 10 -1.</_>
        <_>18 7 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 5 4 -1.</_>
        <_>18 15 5 2 2.</_>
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
        <_>8 22 3 2 -1.</_>
        <_>8 23 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 15 3 -1.</_>
        <_>17 8 5 3 3.</_>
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
        <_>15 6 9 3 -1.</_>
        <_>18 6 3 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 3 10 -1.</_>
        <_>16 2 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 20 18 3 -1.</_>
        <_>5 21 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 15 15 5 -1.</_>
        <_>11 15 5 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 3 10 -1.</_>
        <_>12 13 3 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 26 16 -1.</_>
        <_>1 13 26 8 2.</_>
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
        <_>7 22 16 2 -1.</_>
        <_>15 22 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 18 15 1 -1.</_>
        <_>7 18 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 11 6 -1.</_>
        <_>4 2 11 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 5 4 -1.</_>
        <_>6 15 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 6 14 -1.</_>
        <_>2 6 2 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 21 16 3 -1.</_>
        <_>0 22 16 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 1 6 6 -1.</_>
        <_>22 4 6 3 2.</_>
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
        <_>13 17 6 4 -1.</_>
        <_>13 19 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 2 6 -1.</_>
        <_>18 11 2 3 2.</_>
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
        <_>0 21 1 3 -1.</_>
        <_>0 22 1 1 3.</_>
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
        <_>10 13 18 4 -1.</_>
        <_>16 13 6 4 3.</_>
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
        <_>8 3 13 6 -1.</_>
        <_>8 5 13 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 4 9 -1.</_>
        <_>7 7 2 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 18 3 4 -1.</_>
        <_>17 20 3 2 2.</_>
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
        <_>0 0 27 2 -1.</_>
        <_>9 0 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 27 8 -1.</_>
        <_>10 7 9 8 3.</_>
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
        <_>6 10 19 6 -1.</_>
        <_>6 12 19 2 3.</_>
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
        <_>15 10 2 1 -1.</_>
        <_>16 10 1 1 2.</_>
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
        <_>22 11 2 6 -1.</_>
        <_>23 11 1 6 2.</_>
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
        <_>9 12 11 2 -1.</_>
        <_>9 13 11 1 2.</_>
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
        <_>27 2 1 2 -1.</_>
        <_>27 3 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 1 6 -1.</_>
        <_>8 12 1 3 2.</_>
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
        <_>7 1 16 6 -1.</_>
        <_>7 4 16 3 2.</_>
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
        <_>2 18 24 6 -1.</_>
        <_>2 21 24 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 6 3 10 -1.</_>
        <_>25 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 2 2 -1.</_>
        <_>0 2 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 2 4 -1.</_>
        <_>2 13 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 14 2 4 -1.</_>
        <_>26 14 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 4 2 -1.</_>
        <_>2 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 8 3 -1.</_>
        <_>11 19 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 4 8 -1.</_>
        <_>2 5 2 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 7 8 -1.</_>
        <_>11 6 7 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 13 15 5 -1.</_>
        <_>18 13 5 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 13 6 11 -1.</_>
        <_>20 13 2 11 3.</_>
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
        <_>11 16 2 8 -1.</_>
        <_>11 20 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 2 3 -1.</_>
        <_>14 15 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 2 11 -1.</_>
        <_>17 4 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 12 5 -1.</_>
        <_>18 2 4 5 3.</_>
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
        <_>14 0 5 24 -1.</_>
        <_>14 12 5 12 2.</_>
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
        <_>22 17 6 1 -1.</_>
        <_>24 17 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 3 4 -1.</_>
        <_>9 21 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 27 11 -1.</_>
        <_>10 1 9 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 12 4 2 -1.</_>
        <_>23 13 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 10 15 -1.</_>
        <_>6 9 5 15 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 18 4 -1.</_>
        <_>13 14 6 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 21 1 3 -1.</_>
        <_>26 22 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 1 6 -1.</_>
        <_>12 3 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 7 17 6 -1.</_>
        <_>10 9 17 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 10 2 -1.</_>
        <_>18 14 5 1 2.</_>
        <_>23 15 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 3 1 -1.</_>
        <_>11 9 1 1 3.</_>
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
        <_>11 3 6 7 -1.</_>
        <_>13 3 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 5 4 -1.</_>
        <_>7 17 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 12 6 8 -1.</_>
        <_>21 12 2 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 8 2 -1.</_>
        <_>23 2 4 2 2.</_>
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
        <_>16 16 3 6 -1.</_>
        <_>16 18 3 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 22 14 -1.</_>
        <_>16 10 11 14 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 2 2 -1.</_>
        <_>2 22 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 20 2 -1.</_>
        <_>5 22 20 1 2.</_>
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
        <_>0 9 2 8 -1.</_>
        <_>1 9 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 1 6 -1.</_>
        <_>21 9 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 3 6 -1.</_>
        <_>8 8 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 1 2 9 -1.</_>
        <_>10 4 2 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 6 1 -1.</_>
        <_>16 1 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 2 3 7 -1.</_>
        <_>11 2 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 9 1 -1.</_>
        <_>7 7 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 15 2 -1.</_>
        <_>5 8 5 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 1 2 2 -1.</_>
        <_>16 1 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 7 2 -1.</_>
        <_>16 9 7 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 19 6 4 -1.</_>
        <_>24 19 2 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 10 3 -1.</_>
        <_>9 5 10 1 3.</_>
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
        <_>16 16 5 6 -1.</_>
        <_>16 19 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 16 4 4 -1.</_>
        <_>16 18 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 8 9 -1.</_>
        <_>11 9 8 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 7 14 10 -1.</_>
        <_>1 7 7 5 2.</_>
        <_>8 12 7 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 14 6 -1.</_>
        <_>7 4 14 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 7 27 14 -1.</_>
        <_>0 14 27 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 22 1 2 -1.</_>
        <_>3 23 1 1 2.</_>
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
        <_>26 21 2 3 -1.</_>
        <_>26 22 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 27 19 -1.</_>
        <_>10 0 9 19 3.</_>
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
        <_>2 19 6 4 -1.</_>
        <_>5 19 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 9 3 6 -1.</_>
        <_>18 9 1 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 5 10 -1.</_>
        <_>13 5 5 5 2.</_>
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
        <_>0 6 10 3 -1.</_>
        <_>5 6 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 12 7 -1.</_>
        <_>7 8 6 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 20 9 3 -1.</_>
        <_>21 20 3 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 18 1 -1.</_>
        <_>18 0 9 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 13 12 3 -1.</_>
        <_>10 13 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 12 7 -1.</_>
        <_>20 4 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 12 11 -1.</_>
        <_>12 4 4 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 9 2 -1.</_>
        <_>10 7 3 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 1 3 13 -1.</_>
        <_>10 1 1 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 12 3 4 -1.</_>
        <_>14 14 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 8 5 9 -1.</_>
        <_>11 11 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 2 1 -1.</_>
        <_>12 2 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 6 21 5 -1.</_>
        <_>14 6 7 5 3.</_>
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
        <_>18 19 4 3 -1.</_>
        <_>18 20 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 13 4 -1.</_>
        <_>7 2 13 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 22 16 2 -1.</_>
        <_>11 23 16 1 2.</_>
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
        <_>9 8 1 6 -1.</_>
        <_>9 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 18 2 -1.</_>
        <_>2 9 18 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 6 16 -1.</_>
        <_>21 8 6 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 1 1 8 -1.</_>
        <_>13 5 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 11 6 5 -1.</_>
        <_>25 11 3 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 1 6 -1.</_>
        <_>3 4 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 9 4 -1.</_>
        <_>4 2 3 4 3.</_>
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
        <_>15 21 5 3 -1.</_>
        <_>15 22 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 21 7 -1.</_>
        <_>7 5 7 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 18 2 -1.</_>
        <_>17 22 9 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 21 24 3 -1.</_>
        <_>15 21 12 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 21 2 -1.</_>
        <_>2 21 21 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 10 4 -1.</_>
        <_>6 22 10 2 2.</_>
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
        <_>16 6 10 2 -1.</_>
        <_>16 7 10 1 2.</_>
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
        <_>10 15 5 2 -1.</_>
        <_>10 16 5 1 2.</_>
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
        <_>0 16 3 2 -1.</_>
        <_>1 16 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 25 15 -1.</_>
        <_>0 13 25 5 3.</_>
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
        <_>7 6 14 6 -1.</_>
        <_>7 8 14 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 9 7 4 -1.</_>
        <_>10 11 7 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 15 3 -1.</_>
        <_>6 21 15 1 3.</_>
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
        <_>9 6 8 12 -1.</_>
        <_>9 12 8 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 20 15 -1.</_>
        <_>0 14 20 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 17 18 3 -1.</_>
        <_>3 18 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 3 8 -1.</_>
        <_>2 1 1 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 7 3 11 -1.</_>
        <_>22 7 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 9 6 1 -1.</_>
        <_>21 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 4 1 -1.</_>
        <_>7 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 12 18 -1.</_>
        <_>19 0 4 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 4 4 -1.</_>
        <_>1 13 2 2 2.</_>
        <_>3 15 2 2 2.</_>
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
        <_>6 10 10 8 -1.</_>
        <_>11 10 5 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 2 8 -1.</_>
        <_>6 11 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 2 12 -1.</_>
        <_>1 4 2 4 3.</_>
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
        <_>4 6 4 5 -1.</_>
        <_>6 6 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 10 2 3 -1.</_>
        <_>27 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 4 18 11 -1.</_>
        <_>11 4 9 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 4 8 -1.</_>
        <_>12 7 4 4 2.</_>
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
        <_>1 13 3 1 -1.</_>
        <_>2 13 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 22 10 2 -1.</_>
        <_>14 22 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 24 2 -1.</_>
        <_>13 22 12 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 5 10 8 -1.</_>
        <_>12 5 5 4 2.</_>
        <_>17 9 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 17 9 6 -1.</_>
        <_>10 20 9 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 10 6 2 -1.</_>
        <_>10 10 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 15 11 -1.</_>
        <_>10 7 5 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 1 3 10 -1.</_>
        <_>22 1 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 4 12 -1.</_>
        <_>6 10 4 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 3 6 -1.</_>
        <_>12 4 3 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 13 9 10 -1.</_>
        <_>12 13 3 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 6 3 10 -1.</_>
        <_>17 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 27 3 -1.</_>
        <_>9 17 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 17 9 5 -1.</_>
        <_>17 17 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 4 6 -1.</_>
        <_>11 7 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 14 16 3 -1.</_>
        <_>8 15 16 1 3.</_>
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
        <_>0 0 2 2 -1.</_>
        <_>0 1 2 1 2.</_>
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
        <_>5 0 16 3 -1.</_>
        <_>5 1 16 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 16 2 -1.</_>
        <_>14 20 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 17 10 1 -1.</_>
        <_>9 17 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 1 3 13 -1.</_>
        <_>18 1 1 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 17 15 4 -1.</_>
        <_>5 17 5 4 3.</_>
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
        <_>8 11 12 12 -1.</_>
        <_>12 11 4 12 3.</_>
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
        <_>1 12 6 2 -1.</_>
        <_>3 12 2 2 3.</_>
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
        <_>4 12 6 10 -1.</_>
        <_>6 12 2 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>27 1 1 8 -1.</_>
        <_>27 5 1 4 2.</_>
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
        <_>11 0 5 8 -1.</_>
        <_>11 4 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 6 14 10 -1.</_>
        <_>14 6 7 5 2.</_>
        <_>21 11 7 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 17 4 2 -1.</_>
        <_>24 17 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 12 9 -1.</_>
        <_>10 1 4 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 15 4 9 -1.</_>
        <_>24 18 4 3 3.</_>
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
        <_>26 4 2 12 -1.</_>
        <_>26 10 2 6 2.</_>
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
        <_>3 17 12 1 -1.</_>
        <_>7 17 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 2 5 22 -1.</_>
        <_>11 13 5 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 0 15 8 -1.</_>
        <_>12 0 5 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 5 7 8 -1.</_>
        <_>1 9 7 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 22 9 -1.</_>
        <_>3 10 22 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 5 12 -1.</_>
        <_>5 14 5 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 4 2 -1.</_>
        <_>6 8 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 3 21 21 -1.</_>
        <_>4 10 21 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 6 12 -1.</_>
        <_>1 15 6 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 3 5 -1.</_>
        <_>3 13 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 3 1 2 -1.</_>
        <_>8 4 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 25 15 -1.</_>
        <_>1 7 25 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 1 18 -1.</_>
        <_>25 15 1 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 13 22 6 -1.</_>
        <_>1 16 22 3 2.</_>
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
        <_>10 3 8 12 -1.</_>
        <_>14 3 4 12 2.</_>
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
        <_>13 16 6 2 -1.</_>
        <_>15 16 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 3 12 1 -1.</_>
        <_>20 3 4 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 24 4 -1.</_>
        <_>10 10 8 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 14 6 -1.</_>
        <_>11 7 14 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 17 6 2 -1.</_>
        <_>22 17 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 1 3 14 -1.</_>
        <_>2 1 1 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 2 14 -1.</_>
        <_>1 3 1 14 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 6 10 -1.</_>
        <_>14 14 2 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 24 2 -1.</_>
        <_>12 0 12 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 28 18 -1.</_>
        <_>14 2 14 18 2.</_>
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
        <_>7 6 16 6 -1.</_>
        <_>7 8 16 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 2 2 -1.</_>
        <_>18 2 1 1 2.</_>
        <_>19 3 1 1 2.</_>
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
        <_>11 6 12 4 -1.</_>
        <_>15 6 4 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 11 2 2 -1.</_>
        <_>26 11 1 1 2.</_>
        <_>27 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 6 3 -1.</_>
        <_>18 8 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 10 6 -1.</_>
        <_>16 13 5 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 4 -1.</_>
        <_>14 4 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 7 6 -1.</_>
        <_>0 18 7 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 3 6 19 -1.</_>
        <_>17 3 2 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 8 6 6 -1.</_>
        <_>18 11 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 19 20 3 -1.</_>
        <_>8 20 20 1 3.</_>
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
        <_>26 19 2 4 -1.</_>
        <_>26 21 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 2 3 2 -1.</_>
        <_>1 3 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 15 2 9 -1.</_>
        <_>19 15 1 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 4 10 20 -1.</_>
        <_>18 14 10 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 11 14 4 -1.</_>
        <_>11 11 7 2 2.</_>
        <_>18 13 7 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 4 1 -1.</_>
        <_>12 0 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 2 2 4 -1.</_>
        <_>15 2 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 16 15 8 -1.</_>
        <_>5 16 5 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 3 2 11 -1.</_>
        <_>14 3 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 3 5 -1.</_>
        <_>13 14 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 8 10 -1.</_>
        <_>3 1 4 5 2.</_>
        <_>7 6 4 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 21 4 -1.</_>
        <_>10 4 7 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 1 21 10 -1.</_>
        <_>10 1 7 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 6 5 -1.</_>
        <_>20 15 3 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 20 14 -1.</_>
        <_>8 5 10 7 2.</_>
        <_>18 12 10 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 16 2 -1.</_>
        <_>19 5 8 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 14 8 5 -1.</_>
        <_>15 14 4 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 10 18 -1.</_>
        <_>4 9 10 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 2 6 -1.</_>
        <_>19 13 2 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 28 8 -1.</_>
        <_>0 4 14 4 2.</_>
        <_>14 8 14 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 2 3 13 -1.</_>
        <_>20 2 1 13 3.</_>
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
        <_>2 1 12 2 -1.</_>
        <_>6 1 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 21 2 2 -1.</_>
        <_>14 22 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 8 24 16 -1.</_>
        <_>10 8 8 16 3.</_>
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
        <_>8 3 3 12 -1.</_>
        <_>9 3 1 12 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 4 2 -1.</_>
        <_>21 12 2 1 2.</_>
        <_>23 13 2 1 2.</_>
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
        <_>9 3 5 15 -1.</_>
        <_>9 8 5 5 3.</_>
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
        <_>0 13 6 2 -1.</_>
        <_>2 13 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 10 2 9 -1.</_>
        <_>1 13 2 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 14 6 1 -1.</_>
        <_>18 14 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 8 3 8 -1.</_>
        <_>20 8 1 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 16 18 3 -1.</_>
        <_>4 17 18 1 3.</_>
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
        <_>9 3 3 10 -1.</_>
        <_>10 3 1 10 3.</_>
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
        <_>13 4 9 6 -1.</_>
        <_>16 4 3 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 24 2 -1.</_>
        <_>12 5 8 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 10 8 -1.</_>
        <_>6 3 5 4 2.</_>
        <_>11 7 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
