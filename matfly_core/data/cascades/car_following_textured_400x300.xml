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
      <maxWeakCount>28</maxWeakCount>
      <stageThreshold>-0.995068431</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.0706934184</internalNodes>
          <leafValues>0.609294295 -0.649759531</leafValues></_>
        <_>
          <internalNodes>0 -1 1 0.00649515446</internalNodes>
          <leafValues>-0.444610566 0.385813564</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.0088375397</internalNodes>
          <leafValues>0.382897079 -0.362250417</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.00105649023</internalNodes>
          <leafValues>-0.83092761 0.140534729</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0400163904</internalNodes>
          <leafValues>0.764330268 -0.179087922</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00720767351</internalNodes>
          <leafValues>0.370317072 -0.296132952</leafValues></_>
        <_>
          <internalNodes>0 -1 6 0.0724312663</internalNodes>
          <leafValues>-0.145461053 0.707243323</leafValues></_>
        <_>
          <internalNodes>0 -1 7 0.0014902933</internalNodes>
          <leafValues>0.164636448 -0.692175984</leafValues></_>
        <_>
          <internalNodes>0 -1 8 -0.0101275239</internalNodes>
          <leafValues>0.445169687 -0.224086136</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.0326460451</internalNodes>
          <leafValues>0.506855071 -0.166824594</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.0705800951</internalNodes>
          <leafValues>0.732749045 -0.124026187</leafValues></_>
        <_>
          <internalNodes>0 -1 11 -0.0407833308</internalNodes>
          <leafValues>0.315866619 -0.277598202</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00295362528</internalNodes>
          <leafValues>-0.720552623 0.136667907</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.0740746111</internalNodes>
          <leafValues>0.49731791 -0.165788457</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0102026202</internalNodes>
          <leafValues>0.442244411 -0.175389767</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.00121972931</internalNodes>
          <leafValues>-0.700247288 0.111271113</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0040709204</internalNodes>
          <leafValues>-0.842756569 0.0601911731</leafValues></_>
        <_>
          <internalNodes>0 -1 17 -0.00310479803</internalNodes>
          <leafValues>0.447329521 -0.161939472</leafValues></_>
        <_>
          <internalNodes>0 -1 18 -0.0476224199</internalNodes>
          <leafValues>0.294519663 -0.229850858</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.00214000698</internalNodes>
          <leafValues>-0.592914879 0.13390851</leafValues></_>
        <_>
          <internalNodes>0 -1 20 -0.00448749354</internalNodes>
          <leafValues>0.321858138 -0.207709864</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.0345197842</internalNodes>
          <leafValues>-0.121053487 0.635313451</leafValues></_>
        <_>
          <internalNodes>0 -1 22 -0.0101409256</internalNodes>
          <leafValues>0.38628152 -0.172566161</leafValues></_>
        <_>
          <internalNodes>0 -1 23 -0.0134968013</internalNodes>
          <leafValues>0.297147781 -0.232805833</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.0101638976</internalNodes>
          <leafValues>-0.0911419243 0.722319901</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.000312780438</internalNodes>
          <leafValues>-0.466144234 0.157361999</leafValues></_>
        <_>
          <internalNodes>0 -1 25 0.000311151438</internalNodes>
          <leafValues>0.137199059 -0.508625984</leafValues></_>
        <_>
          <internalNodes>0 -1 26 0.0214655176</internalNodes>
          <leafValues>-0.11158707 0.717977643</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>55</maxWeakCount>
      <stageThreshold>-0.996107638</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 27 -0.139768273</internalNodes>
          <leafValues>0.684340298 -0.574944079</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.156735927</internalNodes>
          <leafValues>0.617424667 -0.187285572</leafValues></_>
        <_>
          <internalNodes>0 -1 29 -0.00758043351</internalNodes>
          <leafValues>0.235078752 -0.300985575</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.00639386568</internalNodes>
          <leafValues>0.361928552 -0.18452926</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.0445430875</internalNodes>
          <leafValues>0.701991618 -0.0809678361</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.010002695</internalNodes>
          <leafValues>0.202978432 -0.303572953</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.0157158189</internalNodes>
          <leafValues>0.466409475 -0.146275774</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -0.00010221955</internalNodes>
          <leafValues>-0.399963409 0.136356935</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.000113305003</internalNodes>
          <leafValues>0.186288446 -0.408260852</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00353828119</internalNodes>
          <leafValues>0.387587726 -0.176076457</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.000294939644</internalNodes>
          <leafValues>-0.578295588 0.0968882218</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.00317431008</internalNodes>
          <leafValues>0.369575918 -0.150957972</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00807853788</internalNodes>
          <leafValues>0.45039171 -0.118081614</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.00940950774</internalNodes>
          <leafValues>0.370723933 -0.142197222</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.00111491419</internalNodes>
          <leafValues>-0.837469041 0.0633328035</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.0621469244</internalNodes>
          <leafValues>0.382164776 -0.148810253</leafValues></_>
        <_>
          <internalNodes>0 -1 42 -0.0413192436</internalNodes>
          <leafValues>0.324004263 -0.189589947</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.0110544302</internalNodes>
          <leafValues>0.386615872 -0.157011226</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00453686668</internalNodes>
          <leafValues>0.59771055 -0.0871892497</leafValues></_>
        <_>
          <internalNodes>0 -1 45 0.107954577</internalNodes>
          <leafValues>-0.0569526181 0.808212936</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.0316521563</internalNodes>
          <leafValues>-0.102859385 0.44209975</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00232899096</internalNodes>
          <leafValues>-0.788678646 0.0748338774</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0015431256</internalNodes>
          <leafValues>0.332261652 -0.173580155</leafValues></_>
        <_>
          <internalNodes>0 -1 48 0.000530909165</internalNodes>
          <leafValues>0.115140505 -0.54632771</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00147361995</internalNodes>
          <leafValues>0.304451823 -0.171807095</leafValues></_>
        <_>
          <internalNodes>0 -1 50 -0.00513837021</internalNodes>
          <leafValues>0.212571263 -0.28555581</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.000106476604</internalNodes>
          <leafValues>-0.416830271 0.114496991</leafValues></_>
        <_>
          <internalNodes>0 -1 52 0.359611988</internalNodes>
          <leafValues>0.0563434064 -0.846728146</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00433657318</internalNodes>
          <leafValues>0.323403031 -0.166260764</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.00240199547</internalNodes>
          <leafValues>-0.590794683 0.0806803107</leafValues></_>
        <_>
          <internalNodes>0 -1 54 0.00135033799</internalNodes>
          <leafValues>0.0860728845 -0.44412607</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.00616764184</internalNodes>
          <leafValues>-0.180569157 0.271270424</leafValues></_>
        <_>
          <internalNodes>0 -1 56 -0.00606804807</internalNodes>
          <leafValues>0.612254322 -0.0711830854</leafValues></_>
        <_>
          <internalNodes>0 -1 57 -0.00134583784</internalNodes>
          <leafValues>-0.560451508 0.0782307759</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0147794615</internalNodes>
          <leafValues>0.696195185 -0.0695140809</leafValues></_>
        <_>
          <internalNodes>0 -1 59 0.0117597096</internalNodes>
          <leafValues>0.0997172296 -0.452259541</leafValues></_>
        <_>
          <internalNodes>0 -1 60 0.00315004331</internalNodes>
          <leafValues>-0.241811678 0.189387918</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.0315895118</internalNodes>
          <leafValues>0.542515934 -0.0966764241</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.00972705521</internalNodes>
          <leafValues>0.122219071 -0.375483096</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.0405509286</internalNodes>
          <leafValues>0.176937521 -0.244692206</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.00511699123</internalNodes>
          <leafValues>-0.122866035 0.42293638</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.133717582</internalNodes>
          <leafValues>-0.880029202 0.0536711887</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.0134559404</internalNodes>
          <leafValues>-0.1068867 0.395121396</leafValues></_>
        <_>
          <internalNodes>0 -1 67 -0.000152296139</internalNodes>
          <leafValues>-0.307011038 0.159149423</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.000473032414</internalNodes>
          <leafValues>-0.52173084 0.0760235116</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.0175629053</internalNodes>
          <leafValues>0.173733518 -0.239197478</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00624391111</internalNodes>
          <leafValues>-0.100768805 0.42591989</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.00389850186</internalNodes>
          <leafValues>-0.0894307792 0.539278686</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.0327313021</internalNodes>
          <leafValues>0.499381185 -0.0937030613</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00174736336</internalNodes>
          <leafValues>0.261712462 -0.171454608</leafValues></_>
        <_>
          <internalNodes>0 -1 74 0.00385409337</internalNodes>
          <leafValues>0.0935994834 -0.479410499</leafValues></_>
        <_>
          <internalNodes>0 -1 75 -0.000905173598</internalNodes>
          <leafValues>0.24580045 -0.177183464</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.0249934681</internalNodes>
          <leafValues>0.714687943 -0.0582845211</leafValues></_>
        <_>
          <internalNodes>0 -1 76 0.023160588</internalNodes>
          <leafValues>-0.0401895717 0.786875606</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.000396772084</internalNodes>
          <leafValues>0.217725381 -0.196850196</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>77</maxWeakCount>
      <stageThreshold>-0.999307334</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 78 -0.177302986</internalNodes>
          <leafValues>0.440203547 -0.53222537</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.083019197</internalNodes>
          <leafValues>0.670370877 -0.149903998</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.00010445826</internalNodes>
          <leafValues>-0.431740433 0.148908019</leafValues></_>
        <_>
          <internalNodes>0 -1 80 0.000111212896</internalNodes>
          <leafValues>0.131126568 -0.469801128</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.000873548677</internalNodes>
          <leafValues>-0.711003065 0.0643708035</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00336636323</internalNodes>
          <leafValues>0.46017921 -0.0800822228</leafValues></_>
        <_>
          <internalNodes>0 -1 83 -0.000809947029</internalNodes>
          <leafValues>-0.640639126 0.0640164241</leafValues></_>
        <_>
          <internalNodes>0 -1 84 0.0015564143</internalNodes>
          <leafValues>-0.130539522 0.294569552</leafValues></_>
        <_>
          <internalNodes>0 -1 24 0.0113175604</internalNodes>
          <leafValues>-0.0732894465 0.642274082</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.00151134399</internalNodes>
          <leafValues>-0.515064299 0.0958556458</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.00853755698</internalNodes>
          <leafValues>0.117901199 -0.330089837</leafValues></_>
        <_>
          <internalNodes>0 -1 87 -0.67003876</internalNodes>
          <leafValues>-0.800931275 0.0408914201</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.00263729412</internalNodes>
          <leafValues>-0.824779868 0.0428411067</leafValues></_>
        <_>
          <internalNodes>0 -1 89 0.001930631</internalNodes>
          <leafValues>-0.143269762 0.339764595</leafValues></_>
        <_>
          <internalNodes>0 -1 90 0.00144849962</internalNodes>
          <leafValues>0.0835628584 -0.491307646</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.0213296823</internalNodes>
          <leafValues>-0.0878936872 0.585828781</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.008747885</internalNodes>
          <leafValues>0.151645765 -0.260183632</leafValues></_>
        <_>
          <internalNodes>0 -1 93 -0.00549099129</internalNodes>
          <leafValues>0.429675579 -0.0992827415</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.00364891253</internalNodes>
          <leafValues>-0.109813981 0.356324732</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.000228263583</internalNodes>
          <leafValues>-0.451112658 0.0907589123</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0351464935</internalNodes>
          <leafValues>0.307422608 -0.134507507</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.000288495678</internalNodes>
          <leafValues>0.0821833909 -0.4844459</leafValues></_>
        <_>
          <internalNodes>0 -1 97 0.00475035422</internalNodes>
          <leafValues>-0.12577489 0.326157987</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00392956613</internalNodes>
          <leafValues>0.48782903 -0.0851441324</leafValues></_>
        <_>
          <internalNodes>0 -1 96 -0.000141845274</internalNodes>
          <leafValues>-0.35665673 0.140828952</leafValues></_>
        <_>
          <internalNodes>0 -1 99 -0.00350436755</internalNodes>
          <leafValues>-0.660624385 0.0516542904</leafValues></_>
        <_>
          <internalNodes>0 -1 100 -0.581972659</internalNodes>
          <leafValues>-0.576738238 0.0614775307</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00675940746</internalNodes>
          <leafValues>0.148966014 -0.342646927</leafValues></_>
        <_>
          <internalNodes>0 -1 102 -0.00451635569</internalNodes>
          <leafValues>0.247829705 -0.159893945</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.00212531909</internalNodes>
          <leafValues>-0.149502978 0.23525323</leafValues></_>
        <_>
          <internalNodes>0 -1 104 -0.00144785643</internalNodes>
          <leafValues>-0.539803743 0.0718581825</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.000647008419</internalNodes>
          <leafValues>0.0729625523 -0.476888776</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.000176065631</internalNodes>
          <leafValues>0.14765729 -0.251826167</leafValues></_>
        <_>
          <internalNodes>0 -1 107 0.00750933774</internalNodes>
          <leafValues>-0.0846649259 0.400592685</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.00211854791</internalNodes>
          <leafValues>-0.20837687 0.176662147</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.0103923939</internalNodes>
          <leafValues>0.592811763 -0.0607767776</leafValues></_>
        <_>
          <internalNodes>0 -1 110 -0.0047103446</internalNodes>
          <leafValues>0.283483326 -0.115890704</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.00149751408</internalNodes>
          <leafValues>-0.456759334 0.0826521367</leafValues></_>
        <_>
          <internalNodes>0 -1 111 -0.000293373188</internalNodes>
          <leafValues>-0.386984169 0.0891658887</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.000463397475</internalNodes>
          <leafValues>0.082551688 -0.542032659</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.00618607365</internalNodes>
          <leafValues>-0.103310101 0.418100327</leafValues></_>
        <_>
          <internalNodes>0 -1 113 0.00719527621</internalNodes>
          <leafValues>-0.151206508 0.259631008</leafValues></_>
        <_>
          <internalNodes>0 -1 114 -0.00309384149</internalNodes>
          <leafValues>0.162905753 -0.220714316</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.0365639888</internalNodes>
          <leafValues>-0.0992588028 0.34478268</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.00780342706</internalNodes>
          <leafValues>0.337535858 -0.0977432206</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.00187851384</internalNodes>
          <leafValues>-0.86719203 0.0397167057</leafValues></_>
        <_>
          <internalNodes>0 -1 118 0.0130572338</internalNodes>
          <leafValues>-0.0695168301 0.55384177</leafValues></_>
        <_>
          <internalNodes>0 -1 119 -0.00381266605</internalNodes>
          <leafValues>0.160951808 -0.211099654</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.00446908269</internalNodes>
          <leafValues>-0.10332749 0.333236396</leafValues></_>
        <_>
          <internalNodes>0 -1 121 -0.0226932168</internalNodes>
          <leafValues>0.274155051 -0.11470513</leafValues></_>
        <_>
          <internalNodes>0 -1 122 0.000442042248</internalNodes>
          <leafValues>0.0724655241 -0.46668011</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.000582585577</internalNodes>
          <leafValues>-0.40936023 0.0906252339</leafValues></_>
        <_>
          <internalNodes>0 -1 124 -0.00103039574</internalNodes>
          <leafValues>0.216434881 -0.146470055</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.00207082252</internalNodes>
          <leafValues>0.248680979 -0.131380633</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.00829495862</internalNodes>
          <leafValues>0.0633792058 -0.575261295</leafValues></_>
        <_>
          <internalNodes>0 -1 127 -0.0374379382</internalNodes>
          <leafValues>-0.74341023 0.0340360999</leafValues></_>
        <_>
          <internalNodes>0 -1 128 0.000397415541</internalNodes>
          <leafValues>-0.141858026 0.224704966</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.0138977477</internalNodes>
          <leafValues>-0.210715652 0.154772073</leafValues></_>
        <_>
          <internalNodes>0 -1 130 0.000117848627</internalNodes>
          <leafValues>0.114437871 -0.310347766</leafValues></_>
        <_>
          <internalNodes>0 -1 131 0.0141626559</internalNodes>
          <leafValues>-0.0489225052 0.740096509</leafValues></_>
        <_>
          <internalNodes>0 -1 16 0.00324415998</internalNodes>
          <leafValues>0.0578997992 -0.57065028</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.00166061858</internalNodes>
          <leafValues>-0.322881371 0.0952429175</leafValues></_>
        <_>
          <internalNodes>0 -1 133 -0.00379352807</internalNodes>
          <leafValues>0.314037293 -0.0991418213</leafValues></_>
        <_>
          <internalNodes>0 -1 134 0.0113251684</internalNodes>
          <leafValues>-0.107806258 0.281074196</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.0605839863</internalNodes>
          <leafValues>0.475495011 -0.0658717752</leafValues></_>
        <_>
          <internalNodes>0 -1 34 -6.95923081e-05</internalNodes>
          <leafValues>-0.261456907 0.112042777</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.00735900691</internalNodes>
          <leafValues>-0.111212328 0.268890321</leafValues></_>
        <_>
          <internalNodes>0 -1 117 0.000799619011</internalNodes>
          <leafValues>0.0771053135 -0.408248633</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.00940765627</internalNodes>
          <leafValues>0.271420151 -0.110631883</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.000877381652</internalNodes>
          <leafValues>0.208584711 -0.139513731</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.00527009554</internalNodes>
          <leafValues>0.494774282 -0.0577916056</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.000831769779</internalNodes>
          <leafValues>0.0644749999 -0.467270315</leafValues></_>
        <_>
          <internalNodes>0 -1 141 0.0834596753</internalNodes>
          <leafValues>0.037569575 -0.701328933</leafValues></_>
        <_>
          <internalNodes>0 -1 142 -0.00402784394</internalNodes>
          <leafValues>0.268002212 -0.108869553</leafValues></_>
        <_>
          <internalNodes>0 -1 143 -0.0256408099</internalNodes>
          <leafValues>0.210138649 -0.149459586</leafValues></_>
        <_>
          <internalNodes>0 -1 56 0.00816316344</internalNodes>
          <leafValues>-0.0617217384 0.65153116</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.00241894415</internalNodes>
          <leafValues>-0.650590897 0.0568795875</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>103</maxWeakCount>
      <stageThreshold>-0.87609148</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 145 -0.0826648027</internalNodes>
          <leafValues>0.29706201 -0.534320891</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0608543232</internalNodes>
          <leafValues>0.366997033 -0.174668908</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.000225126627</internalNodes>
          <leafValues>0.128704816 -0.366166204</leafValues></_>
        <_>
          <internalNodes>0 -1 123 0.000722975004</internalNodes>
          <leafValues>0.0718152374 -0.482603371</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.000485916273</internalNodes>
          <leafValues>-0.449462861 0.127932042</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.0455340296</internalNodes>
          <leafValues>-0.0791135877 0.637587428</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -0.00194204238</internalNodes>
          <leafValues>-0.394320875 0.0860510617</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0164786689</internalNodes>
          <leafValues>-0.363703281 0.109837227</leafValues></_>
        <_>
          <internalNodes>0 -1 151 0.361984879</internalNodes>
          <leafValues>0.0381782018 -0.852448642</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.109450758</internalNodes>
          <leafValues>0.294056743 -0.129987538</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.00122189964</internalNodes>
          <leafValues>0.274594873 -0.133090377</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.00146548986</internalNodes>
          <leafValues>-0.62822479 0.0511496626</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00477211084</internalNodes>
          <leafValues>0.548485935 -0.0586279854</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.00152531231</internalNodes>
          <leafValues>0.127290741 -0.246101528</leafValues></_>
        <_>
          <internalNodes>0 -1 157 0.000694421818</internalNodes>
          <leafValues>-0.176188916 0.192314669</leafValues></_>
        <_>
          <internalNodes>0 -1 158 0.000641813735</internalNodes>
          <leafValues>0.0722208768 -0.451418012</leafValues></_>
        <_>
          <internalNodes>0 -1 159 -0.0337084606</internalNodes>
          <leafValues>0.261484176 -0.11848826</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -0.220332354</internalNodes>
          <leafValues>-0.883672714 0.0317509323</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.000114515278</internalNodes>
          <leafValues>0.118365221 -0.233669981</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.496887982</internalNodes>
          <leafValues>-0.709290743 0.0364415012</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.000403291313</internalNodes>
          <leafValues>0.18819122 -0.135554537</leafValues></_>
        <_>
          <internalNodes>0 -1 164 0.0535109192</internalNodes>
          <leafValues>0.0385783911 -0.632657409</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.104624763</internalNodes>
          <leafValues>0.0208603889 -0.956084251</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.000102568651</internalNodes>
          <leafValues>-0.274708539 0.0842752308</leafValues></_>
        <_>
          <internalNodes>0 -1 166 0.00664739637</internalNodes>
          <leafValues>-0.1215773 0.222277179</leafValues></_>
        <_>
          <internalNodes>0 -1 58 -0.0104290023</internalNodes>
          <leafValues>0.441252261 -0.0703163594</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.0276569054</internalNodes>
          <leafValues>-0.0950755775 0.30967927</leafValues></_>
        <_>
          <internalNodes>0 -1 168 -0.0138769168</internalNodes>
          <leafValues>0.197394505 -0.153159514</leafValues></_>
        <_>
          <internalNodes>0 -1 169 -0.00609862898</internalNodes>
          <leafValues>0.443064034 -0.0702635497</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.00332765747</internalNodes>
          <leafValues>-0.64986974 0.045668181</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00952254981</internalNodes>
          <leafValues>0.513326705 -0.0611529388</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.000107478249</internalNodes>
          <leafValues>0.108544752 -0.242891803</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.0181504339</internalNodes>
          <leafValues>0.261438936 -0.115610518</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.00450775074</internalNodes>
          <leafValues>-0.122112066 0.239155173</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.00124238851</internalNodes>
          <leafValues>-0.820062876 0.0318512432</leafValues></_>
        <_>
          <internalNodes>0 -1 175 0.00128581771</internalNodes>
          <leafValues>-0.121759467 0.236084729</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.000436340692</internalNodes>
          <leafValues>-0.345823914 0.0791580975</leafValues></_>
        <_>
          <internalNodes>0 -1 177 -0.0395210758</internalNodes>
          <leafValues>-0.17170842 0.156107247</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.000358138699</internalNodes>
          <leafValues>0.062623091 -0.410504311</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.00259720907</internalNodes>
          <leafValues>0.155973792 -0.155284062</leafValues></_>
        <_>
          <internalNodes>0 -1 176 0.000430846296</internalNodes>
          <leafValues>0.0687420517 -0.379392982</leafValues></_>
        <_>
          <internalNodes>0 -1 179 0.00517751928</internalNodes>
          <leafValues>-0.0919131339 0.292825311</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0147944186</internalNodes>
          <leafValues>0.273058921 -0.093171224</leafValues></_>
        <_>
          <internalNodes>0 -1 181 0.00789851416</internalNodes>
          <leafValues>-0.113674991 0.212438136</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.00350499805</internalNodes>
          <leafValues>-0.601348579 0.0409691222</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.00649441779</internalNodes>
          <leafValues>-0.0433821715 0.686315417</leafValues></_>
        <_>
          <internalNodes>0 -1 184 8.20190908e-05</internalNodes>
          <leafValues>0.109695971 -0.215935215</leafValues></_>
        <_>
          <internalNodes>0 -1 185 -0.0260472782</internalNodes>
          <leafValues>0.276658148 -0.102013625</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.00201955484</internalNodes>
          <leafValues>0.131465062 -0.231078461</leafValues></_>
        <_>
          <internalNodes>0 -1 187 -0.00383382384</internalNodes>
          <leafValues>-0.364370406 0.0706540495</leafValues></_>
        <_>
          <internalNodes>0 -1 188 -0.0163977761</internalNodes>
          <leafValues>0.503790677 -0.050750237</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.000941013568</internalNodes>
          <leafValues>-0.132976249 0.209746465</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.00181860151</internalNodes>
          <leafValues>0.114957608 -0.225579679</leafValues></_>
        <_>
          <internalNodes>0 -1 191 0.00403370755</internalNodes>
          <leafValues>-0.0656890944 0.424750984</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.00257143774</internalNodes>
          <leafValues>-0.50066179 0.0552534424</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.000208406418</internalNodes>
          <leafValues>-0.195413738 0.129024923</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00895395502</internalNodes>
          <leafValues>0.413089752 -0.0646279305</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.00695652794</internalNodes>
          <leafValues>0.278277427 -0.0874044597</leafValues></_>
        <_>
          <internalNodes>0 -1 196 -0.00192826486</internalNodes>
          <leafValues>-0.563771605 0.0436838791</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.00205580564</internalNodes>
          <leafValues>0.239371419 -0.104573809</leafValues></_>
        <_>
          <internalNodes>0 -1 198 -0.00328809442</internalNodes>
          <leafValues>0.247534662 -0.097228013</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.00157806207</internalNodes>
          <leafValues>0.118675932 -0.227792636</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.0143517144</internalNodes>
          <leafValues>-0.0960482731 0.245635256</leafValues></_>
        <_>
          <internalNodes>0 -1 201 -0.00889916159</internalNodes>
          <leafValues>0.173560917 -0.169227317</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.0018337958</internalNodes>
          <leafValues>0.137880087 -0.212931961</leafValues></_>
        <_>
          <internalNodes>0 -1 203 0.00126211019</internalNodes>
          <leafValues>0.0425489545 -0.552539706</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.00472187903</internalNodes>
          <leafValues>-0.108183332 0.218600497</leafValues></_>
        <_>
          <internalNodes>0 -1 205 0.000566832605</internalNodes>
          <leafValues>0.0691251084 -0.348851025</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.004108225</internalNodes>
          <leafValues>-0.0478839986 0.537053645</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00271534268</internalNodes>
          <leafValues>0.326467961 -0.0777904391</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.00334015838</internalNodes>
          <leafValues>-0.0659506693 0.420399576</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00114353455</internalNodes>
          <leafValues>0.0542667024 -0.492798239</leafValues></_>
        <_>
          <internalNodes>0 -1 150 0.0117829964</internalNodes>
          <leafValues>0.0787514448 -0.298879594</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.00103484374</internalNodes>
          <leafValues>0.040743202 -0.543810248</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.202711359</internalNodes>
          <leafValues>-0.597013056 0.0321973562</leafValues></_>
        <_>
          <internalNodes>0 -1 210 0.00411501434</internalNodes>
          <leafValues>-0.0744049028 0.310250521</leafValues></_>
        <_>
          <internalNodes>0 -1 211 0.00060223398</internalNodes>
          <leafValues>-0.125318885 0.181917265</leafValues></_>
        <_>
          <internalNodes>0 -1 43 -0.00711334217</internalNodes>
          <leafValues>0.236720428 -0.133571714</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00340159889</internalNodes>
          <leafValues>-0.576981723 0.0403763875</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.0121651608</internalNodes>
          <leafValues>-0.0655022413 0.392439902</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.00458467659</internalNodes>
          <leafValues>0.0893776566 -0.277745277</leafValues></_>
        <_>
          <internalNodes>0 -1 215 -0.0534127317</internalNodes>
          <leafValues>-0.69100064 0.0326578096</leafValues></_>
        <_>
          <internalNodes>0 -1 216 -6.39187492e-05</internalNodes>
          <leafValues>-0.23665747 0.0950584337</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.0291760247</internalNodes>
          <leafValues>0.349929273 -0.0664906949</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.00164147769</internalNodes>
          <leafValues>-0.404720902 0.0577433854</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.0341844186</internalNodes>
          <leafValues>0.298727751 -0.0882077515</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.03657699</internalNodes>
          <leafValues>0.081636779 -0.300435722</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.00223253155</internalNodes>
          <leafValues>0.205051601 -0.116249807</leafValues></_>
        <_>
          <internalNodes>0 -1 222 -0.00336075155</internalNodes>
          <leafValues>-0.513544202 0.044036936</leafValues></_>
        <_>
          <internalNodes>0 -1 223 0.00326563022</internalNodes>
          <leafValues>-0.105399691 0.241654053</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00266125379</internalNodes>
          <leafValues>0.214773238 -0.109580576</leafValues></_>
        <_>
          <internalNodes>0 -1 208 -0.00076871994</internalNodes>
          <leafValues>-0.36469841 0.0625935867</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.102988556</internalNodes>
          <leafValues>-0.074885942 0.3196522</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.000261806592</internalNodes>
          <leafValues>0.198075891 -0.136349693</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.00192639942</internalNodes>
          <leafValues>-0.263224483 0.0956372321</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -0.000256611791</internalNodes>
          <leafValues>-0.365444064 0.0658978224</leafValues></_>
        <_>
          <internalNodes>0 -1 228 0.00538349897</internalNodes>
          <leafValues>-0.109621339 0.219066173</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.0181657355</internalNodes>
          <leafValues>-0.0424666218 0.539083838</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.00032400724</internalNodes>
          <leafValues>-0.419546157 0.0581826866</leafValues></_>
        <_>
          <internalNodes>0 -1 230 0.000125877472</internalNodes>
          <leafValues>0.0888473392 -0.251104027</leafValues></_>
        <_>
          <internalNodes>0 -1 231 -0.00198317319</internalNodes>
          <leafValues>0.25495699 -0.0947805345</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.00755342375</internalNodes>
          <leafValues>0.294558138 -0.0800355896</leafValues></_>
        <_>
          <internalNodes>0 -1 232 0.0100740865</internalNodes>
          <leafValues>-0.113466457 0.246781588</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>127</maxWeakCount>
      <stageThreshold>-0.883930683</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 233 0.00301404553</internalNodes>
          <leafValues>-0.597674429 -0.106007069</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.0325024128</internalNodes>
          <leafValues>-0.144979954 0.437589765</leafValues></_>
        <_>
          <internalNodes>0 -1 235 -0.0119187571</internalNodes>
          <leafValues>0.433634281 -0.0805416033</leafValues></_>
        <_>
          <internalNodes>0 -1 236 9.97370516e-05</internalNodes>
          <leafValues>0.101550221 -0.339345425</leafValues></_>
        <_>
          <internalNodes>0 -1 236 -0.000113375783</internalNodes>
          <leafValues>-0.363025069 0.136364132</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.00327541353</internalNodes>
          <leafValues>0.358227551 -0.0945100412</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.00251646969</internalNodes>
          <leafValues>-0.161726683 0.183150873</leafValues></_>
        <_>
          <internalNodes>0 -1 239 -0.0486631393</internalNodes>
          <leafValues>0.404520512 -0.0577616692</leafValues></_>
        <_>
          <internalNodes>0 -1 240 -0.000105342726</internalNodes>
          <leafValues>-0.226369679 0.129427254</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.00179146905</internalNodes>
          <leafValues>0.233511075 -0.115027264</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.000874440302</internalNodes>
          <leafValues>-0.427797109 0.0521516353</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.0102986004</internalNodes>
          <leafValues>0.1812094 -0.133440658</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.00185869692</internalNodes>
          <leafValues>0.0749696121 -0.299277663</leafValues></_>
        <_>
          <internalNodes>0 -1 244 0.00206738268</internalNodes>
          <leafValues>-0.0806083158 0.313361853</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.146703705</internalNodes>
          <leafValues>-0.0406369269 0.550120652</leafValues></_>
        <_>
          <internalNodes>0 -1 246 -0.0300446562</internalNodes>
          <leafValues>0.0951660201 -0.254698515</leafValues></_>
        <_>
          <internalNodes>0 -1 247 -0.000162962067</internalNodes>
          <leafValues>-0.165393084 0.129414216</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00999768265</internalNodes>
          <leafValues>-0.0478118956 0.497742474</leafValues></_>
        <_>
          <internalNodes>0 -1 249 -0.0475185588</internalNodes>
          <leafValues>0.440856874 -0.0441907421</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.0070267939</internalNodes>
          <leafValues>-0.0705996677 0.278283507</leafValues></_>
        <_>
          <internalNodes>0 -1 251 -0.0352152362</internalNodes>
          <leafValues>-0.471759617 0.0458663106</leafValues></_>
        <_>
          <internalNodes>0 -1 252 0.000748042832</internalNodes>
          <leafValues>-0.115857229 0.191811055</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.000372405251</internalNodes>
          <leafValues>0.0922366083 -0.254928023</leafValues></_>
        <_>
          <internalNodes>0 -1 254 0.00243318453</internalNodes>
          <leafValues>-0.104414284 0.244196504</leafValues></_>
        <_>
          <internalNodes>0 -1 255 0.00180169009</internalNodes>
          <leafValues>0.0474627316 -0.501004457</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.00261144969</internalNodes>
          <leafValues>0.335646063 -0.0730620399</leafValues></_>
        <_>
          <internalNodes>0 -1 257 0.000225548618</internalNodes>
          <leafValues>0.0724399239 -0.291211307</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.00199771393</internalNodes>
          <leafValues>-0.112368986 0.182361975</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.0121459337</internalNodes>
          <leafValues>0.0323979631 -0.623434782</leafValues></_>
        <_>
          <internalNodes>0 -1 260 0.00352364732</internalNodes>
          <leafValues>-0.105678275 0.217861742</leafValues></_>
        <_>
          <internalNodes>0 -1 261 -0.00561199849</internalNodes>
          <leafValues>0.214800134 -0.0997012854</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.019689966</internalNodes>
          <leafValues>0.712864399 -0.0322894379</leafValues></_>
        <_>
          <internalNodes>0 -1 262 0.000273520534</internalNodes>
          <leafValues>0.0775042921 -0.302913427</leafValues></_>
        <_>
          <internalNodes>0 -1 263 0.00132698868</internalNodes>
          <leafValues>-0.0905079246 0.241106004</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.000312944816</internalNodes>
          <leafValues>0.0676413774 -0.333803564</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.00209924974</internalNodes>
          <leafValues>0.226738229 -0.0890784264</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00525974529</internalNodes>
          <leafValues>0.176434085 -0.135973617</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.0413387045</internalNodes>
          <leafValues>0.292849183 -0.0730763525</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.097236529</internalNodes>
          <leafValues>-0.0600145422 0.414881974</leafValues></_>
        <_>
          <internalNodes>0 -1 267 -0.00646600034</internalNodes>
          <leafValues>0.232132167 -0.113734208</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.000255724619</internalNodes>
          <leafValues>0.0676796585 -0.323993325</leafValues></_>
        <_>
          <internalNodes>0 -1 269 -0.0107320026</internalNodes>
          <leafValues>0.392397672 -0.0568236187</leafValues></_>
        <_>
          <internalNodes>0 -1 94 0.000414963579</internalNodes>
          <leafValues>0.0553384013 -0.393578857</leafValues></_>
        <_>
          <internalNodes>0 -1 270 0.0065253689</internalNodes>
          <leafValues>-0.0484020859 0.475057125</leafValues></_>
        <_>
          <internalNodes>0 -1 271 -0.00989893731</internalNodes>
          <leafValues>0.606658459 -0.0284134708</leafValues></_>
        <_>
          <internalNodes>0 -1 272 0.00627766177</internalNodes>
          <leafValues>-0.0314104185 0.565767765</leafValues></_>
        <_>
          <internalNodes>0 -1 273 -0.0723024756</internalNodes>
          <leafValues>0.204892814 -0.115348764</leafValues></_>
        <_>
          <internalNodes>0 -1 274 -0.000600991771</internalNodes>
          <leafValues>0.167780191 -0.123102583</leafValues></_>
        <_>
          <internalNodes>0 -1 275 -0.0464836918</internalNodes>
          <leafValues>-0.67027384 0.0314614214</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -8.67206472e-05</internalNodes>
          <leafValues>-0.265889853 0.0685349479</leafValues></_>
        <_>
          <internalNodes>0 -1 276 -0.00288315327</internalNodes>
          <leafValues>-0.367251426 0.050543759</leafValues></_>
        <_>
          <internalNodes>0 -1 277 -0.00281203422</internalNodes>
          <leafValues>0.296978712 -0.0664434358</leafValues></_>
        <_>
          <internalNodes>0 -1 278 0.000557646388</internalNodes>
          <leafValues>-0.108224273 0.190617323</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.00485363184</internalNodes>
          <leafValues>0.293471813 -0.0740764588</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00212640292</internalNodes>
          <leafValues>-0.372685909 0.0546398051</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00168754533</internalNodes>
          <leafValues>-0.364808798 0.0491366163</leafValues></_>
        <_>
          <internalNodes>0 -1 280 0.11750412</internalNodes>
          <leafValues>0.0157139022 -1.</leafValues></_>
        <_>
          <internalNodes>0 -1 281 0.0100136343</internalNodes>
          <leafValues>-0.0431738347 0.528970778</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.274744898</internalNodes>
          <leafValues>-0.821825027 0.0257258434</leafValues></_>
        <_>
          <internalNodes>0 -1 283 0.0043253121</internalNodes>
          <leafValues>0.0212277435 -0.69152534</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.000849327305</internalNodes>
          <leafValues>0.179675028 -0.106683932</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.0479811504</internalNodes>
          <leafValues>-0.708299637 0.0269981455</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.00135421811</internalNodes>
          <leafValues>-0.118509911 0.153680131</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.000102845079</internalNodes>
          <leafValues>0.149623066 -0.132288978</leafValues></_>
        <_>
          <internalNodes>0 -1 287 0.0406457633</internalNodes>
          <leafValues>0.0928207487 -0.236260772</leafValues></_>
        <_>
          <internalNodes>0 -1 125 0.00181278831</internalNodes>
          <leafValues>-0.0948958099 0.240966201</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.00015782757</internalNodes>
          <leafValues>0.0643196777 -0.296569079</leafValues></_>
        <_>
          <internalNodes>0 -1 288 0.0135668674</internalNodes>
          <leafValues>-0.038023293 0.494221777</leafValues></_>
        <_>
          <internalNodes>0 -1 289 -0.0277881809</internalNodes>
          <leafValues>-0.345200568 0.0603525154</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.0121711949</internalNodes>
          <leafValues>-0.031303484 0.660349429</leafValues></_>
        <_>
          <internalNodes>0 -1 291 0.00030874589</internalNodes>
          <leafValues>-0.146599501 0.140111148</leafValues></_>
        <_>
          <internalNodes>0 -1 292 8.07902397e-05</internalNodes>
          <leafValues>0.10163793 -0.197862938</leafValues></_>
        <_>
          <internalNodes>0 -1 293 0.00291701104</internalNodes>
          <leafValues>0.0482908636 -0.404854</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.0033675232</internalNodes>
          <leafValues>-0.0655056909 0.335076779</leafValues></_>
        <_>
          <internalNodes>0 -1 295 -0.0016968213</internalNodes>
          <leafValues>0.184685394 -0.105812512</leafValues></_>
        <_>
          <internalNodes>0 -1 296 0.0378999151</internalNodes>
          <leafValues>0.0765850842 -0.247632727</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.000851945544</internalNodes>
          <leafValues>0.0498229824 -0.377159953</leafValues></_>
        <_>
          <internalNodes>0 -1 298 -0.00296434364</internalNodes>
          <leafValues>0.274794251 -0.0762694329</leafValues></_>
        <_>
          <internalNodes>0 -1 299 0.271844774</internalNodes>
          <leafValues>0.0265387334 -0.792327166</leafValues></_>
        <_>
          <internalNodes>0 -1 268 -0.00026166637</internalNodes>
          <leafValues>-0.311970294 0.0569726638</leafValues></_>
        <_>
          <internalNodes>0 -1 300 -0.00450210925</internalNodes>
          <leafValues>0.469191819 -0.0425635129</leafValues></_>
        <_>
          <internalNodes>0 -1 200 0.0323303789</internalNodes>
          <leafValues>-0.0688822493 0.282237738</leafValues></_>
        <_>
          <internalNodes>0 -1 301 -0.0163416099</internalNodes>
          <leafValues>0.497235268 -0.0513317548</leafValues></_>
        <_>
          <internalNodes>0 -1 217 -0.00479375292</internalNodes>
          <leafValues>0.185259596 -0.10794007</leafValues></_>
        <_>
          <internalNodes>0 -1 302 0.00267747673</internalNodes>
          <leafValues>0.0526361801 -0.383293062</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.000203017582</internalNodes>
          <leafValues>0.106730185 -0.183952987</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.00507903844</internalNodes>
          <leafValues>-0.0748262927 0.302232116</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.0057224324</internalNodes>
          <leafValues>0.36905539 -0.0603573062</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.031783741</internalNodes>
          <leafValues>0.66941601 -0.0287656114</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0044703465</internalNodes>
          <leafValues>-0.840819836 0.0297855828</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00238188636</internalNodes>
          <leafValues>0.27189669 -0.0760229677</leafValues></_>
        <_>
          <internalNodes>0 -1 307 0.00246579456</internalNodes>
          <leafValues>0.0800686553 -0.271217048</leafValues></_>
        <_>
          <internalNodes>0 -1 308 0.0312968455</internalNodes>
          <leafValues>0.0316999666 -0.609943926</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.0156929716</internalNodes>
          <leafValues>-0.401868492 0.0431838892</leafValues></_>
        <_>
          <internalNodes>0 -1 309 -0.0149226207</internalNodes>
          <leafValues>0.0920921415 -0.195098206</leafValues></_>
        <_>
          <internalNodes>0 -1 310 0.158650935</internalNodes>
          <leafValues>-0.0457197018 0.377268285</leafValues></_>
        <_>
          <internalNodes>0 -1 311 8.1627797e-05</internalNodes>
          <leafValues>0.0954679102 -0.20265612</leafValues></_>
        <_>
          <internalNodes>0 -1 312 0.0138461767</internalNodes>
          <leafValues>-0.111472532 0.183482036</leafValues></_>
        <_>
          <internalNodes>0 -1 313 -0.00462495536</internalNodes>
          <leafValues>-0.553874791 0.036046546</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.00133628375</internalNodes>
          <leafValues>0.281727165 -0.0701325759</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.0158767216</internalNodes>
          <leafValues>-0.0242672917 0.744673014</leafValues></_>
        <_>
          <internalNodes>0 -1 316 -0.00604967866</internalNodes>
          <leafValues>0.338518739 -0.0520990975</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.00121490308</internalNodes>
          <leafValues>-0.0960947052 0.191040471</leafValues></_>
        <_>
          <internalNodes>0 -1 318 -0.00148133619</internalNodes>
          <leafValues>0.13758935 -0.146016061</leafValues></_>
        <_>
          <internalNodes>0 -1 165 0.104766056</internalNodes>
          <leafValues>0.0196895618 -1.</leafValues></_>
        <_>
          <internalNodes>0 -1 319 -0.0664322674</internalNodes>
          <leafValues>-0.632282317 0.0201817285</leafValues></_>
        <_>
          <internalNodes>0 -1 320 0.143825918</internalNodes>
          <leafValues>0.018465396 -0.814402282</leafValues></_>
        <_>
          <internalNodes>0 -1 321 0.00171299127</internalNodes>
          <leafValues>-0.139886394 0.140835866</leafValues></_>
        <_>
          <internalNodes>0 -1 322 -0.00268250378</internalNodes>
          <leafValues>0.20779036 -0.0885805339</leafValues></_>
        <_>
          <internalNodes>0 -1 323 0.00527052023</internalNodes>
          <leafValues>-0.0357861929 0.51310575</leafValues></_>
        <_>
          <internalNodes>0 -1 324 0.000558713742</internalNodes>
          <leafValues>-0.149977863 0.138842657</leafValues></_>
        <_>
          <internalNodes>0 -1 325 0.000419742224</internalNodes>
          <leafValues>0.0494525433 -0.398938596</leafValues></_>
        <_>
          <internalNodes>0 -1 326 0.000113880538</internalNodes>
          <leafValues>0.104083873 -0.183558643</leafValues></_>
        <_>
          <internalNodes>0 -1 327 -0.0050105555</internalNodes>
          <leafValues>0.322524607 -0.0576447621</leafValues></_>
        <_>
          <internalNodes>0 -1 112 0.0303917415</internalNodes>
          <leafValues>-0.0250160787 0.703070223</leafValues></_>
        <_>
          <internalNodes>0 -1 328 0.000231677812</internalNodes>
          <leafValues>0.0674175546 -0.307295203</leafValues></_>
        <_>
          <internalNodes>0 -1 329 -0.00133717654</internalNodes>
          <leafValues>0.249884471 -0.0809914246</leafValues></_>
        <_>
          <internalNodes>0 -1 330 0.00641201064</internalNodes>
          <leafValues>-0.0391243733 0.435632259</leafValues></_>
        <_>
          <internalNodes>0 -1 331 0.000543495</internalNodes>
          <leafValues>-0.130797118 0.154260889</leafValues></_>
        <_>
          <internalNodes>0 -1 332 0.000219426132</internalNodes>
          <leafValues>0.0988653228 -0.19907245</leafValues></_>
        <_>
          <internalNodes>0 -1 333 -0.00519587845</internalNodes>
          <leafValues>0.17352502 -0.113286488</leafValues></_>
        <_>
          <internalNodes>0 -1 334 0.361072183</internalNodes>
          <leafValues>0.0265263133 -0.746939242</leafValues></_>
        <_>
          <internalNodes>0 -1 207 -0.000352985517</internalNodes>
          <leafValues>-0.237299591 0.0754723996</leafValues></_>
        <_>
          <internalNodes>0 -1 335 -0.00222476851</internalNodes>
          <leafValues>0.198607668 -0.0961019695</leafValues></_>
        <_>
          <internalNodes>0 -1 336 0.00374630839</internalNodes>
          <leafValues>-0.0540036336 0.340150863</leafValues></_>
        <_>
          <internalNodes>0 -1 337 0.00212371</internalNodes>
          <leafValues>0.0382721648 -0.534785509</leafValues></_>
        <_>
          <internalNodes>0 -1 338 0.00811626017</internalNodes>
          <leafValues>0.0157008655 -0.898682952</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>128</maxWeakCount>
      <stageThreshold>-0.5110116</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 339 -0.0775969177</internalNodes>
          <leafValues>0.284384698 -0.239476472</leafValues></_>
        <_>
          <internalNodes>0 -1 340 -0.0142688723</internalNodes>
          <leafValues>0.275729239 -0.132532328</leafValues></_>
        <_>
          <internalNodes>0 -1 341 0.10698615</internalNodes>
          <leafValues>-0.0999252051 0.595104456</leafValues></_>
        <_>
          <internalNodes>0 -1 342 -0.00115757273</internalNodes>
          <leafValues>0.330893308 -0.0617630593</leafValues></_>
        <_>
          <internalNodes>0 -1 343 0.0544700213</internalNodes>
          <leafValues>0.0466952212 -0.567791462</leafValues></_>
        <_>
          <internalNodes>0 -1 344 -0.169603184</internalNodes>
          <leafValues>-0.598707557 0.0585920103</leafValues></_>
        <_>
          <internalNodes>0 -1 46 -0.00182015123</internalNodes>
          <leafValues>-0.638290882 0.0411838517</leafValues></_>
        <_>
          <internalNodes>0 -1 345 -0.0102802161</internalNodes>
          <leafValues>-0.182705194 0.148699015</leafValues></_>
        <_>
          <internalNodes>0 -1 346 -0.000114586815</internalNodes>
          <leafValues>-0.271722734 0.0858711451</leafValues></_>
        <_>
          <internalNodes>0 -1 347 0.00181258167</internalNodes>
          <leafValues>-0.0995117873 0.23921065</leafValues></_>
        <_>
          <internalNodes>0 -1 348 -0.00170484383</internalNodes>
          <leafValues>-0.380262643 0.0407437161</leafValues></_>
        <_>
          <internalNodes>0 -1 349 0.000537118001</internalNodes>
          <leafValues>-0.119128898 0.180194184</leafValues></_>
        <_>
          <internalNodes>0 -1 350 0.00237119291</internalNodes>
          <leafValues>-0.106181383 0.207272321</leafValues></_>
        <_>
          <internalNodes>0 -1 351 -0.00714369025</internalNodes>
          <leafValues>0.249114022 -0.107521802</leafValues></_>
        <_>
          <internalNodes>0 -1 212 0.00355983898</internalNodes>
          <leafValues>0.0344372876 -0.671619296</leafValues></_>
        <_>
          <internalNodes>0 -1 130 7.774408e-05</internalNodes>
          <leafValues>0.0956913382 -0.227385208</leafValues></_>
        <_>
          <internalNodes>0 -1 352 0.00121187803</internalNodes>
          <leafValues>-0.137557268 0.156612128</leafValues></_>
        <_>
          <internalNodes>0 -1 353 -0.00117614097</internalNodes>
          <leafValues>0.185038835 -0.119842574</leafValues></_>
        <_>
          <internalNodes>0 -1 354 -0.00383246411</internalNodes>
          <leafValues>0.160402626 -0.128868684</leafValues></_>
        <_>
          <internalNodes>0 -1 105 -0.00179375056</internalNodes>
          <leafValues>-0.628603578 0.0408622101</leafValues></_>
        <_>
          <internalNodes>0 -1 355 -0.00436833128</internalNodes>
          <leafValues>0.267181695 -0.083726719</leafValues></_>
        <_>
          <internalNodes>0 -1 356 -0.00709469337</internalNodes>
          <leafValues>-0.477770567 0.0500924028</leafValues></_>
        <_>
          <internalNodes>0 -1 357 -0.000324805384</internalNodes>
          <leafValues>0.166721731 -0.124570787</leafValues></_>
        <_>
          <internalNodes>0 -1 358 -0.0114912856</internalNodes>
          <leafValues>-0.64683193 0.0325358398</leafValues></_>
        <_>
          <internalNodes>0 -1 359 0.0514635593</internalNodes>
          <leafValues>-0.0446519777 0.51660049</leafValues></_>
        <_>
          <internalNodes>0 -1 360 -0.00313619571</internalNodes>
          <leafValues>0.095393464 -0.257321447</leafValues></_>
        <_>
          <internalNodes>0 -1 361 0.0587870069</internalNodes>
          <leafValues>0.0328992605 -0.547364116</leafValues></_>
        <_>
          <internalNodes>0 -1 98 -0.00921754818</internalNodes>
          <leafValues>0.622969985 -0.035247162</leafValues></_>
        <_>
          <internalNodes>0 -1 362 -0.00240095379</internalNodes>
          <leafValues>0.388957411 -0.047205355</leafValues></_>
        <_>
          <internalNodes>0 -1 363 -0.00181782688</internalNodes>
          <leafValues>-0.466729909 0.0516415499</leafValues></_>
        <_>
          <internalNodes>0 -1 364 -0.00416731462</internalNodes>
          <leafValues>0.543915033 -0.0421281569</leafValues></_>
        <_>
          <internalNodes>0 -1 365 -0.00258928072</internalNodes>
          <leafValues>-0.38798058 0.0564182252</leafValues></_>
        <_>
          <internalNodes>0 -1 366 -0.000476675428</internalNodes>
          <leafValues>-0.232907936 0.0814587697</leafValues></_>
        <_>
          <internalNodes>0 -1 367 0.00687953737</internalNodes>
          <leafValues>0.0360588133 -0.510497868</leafValues></_>
        <_>
          <internalNodes>0 -1 368 0.0031477171</internalNodes>
          <leafValues>-0.0960357189 0.260365516</leafValues></_>
        <_>
          <internalNodes>0 -1 369 -0.00118793943</internalNodes>
          <leafValues>0.203019351 -0.0928983092</leafValues></_>
        <_>
          <internalNodes>0 -1 370 -0.0119835148</internalNodes>
          <leafValues>-0.746658862 0.0235434119</leafValues></_>
        <_>
          <internalNodes>0 -1 371 -0.0133267622</internalNodes>
          <leafValues>-0.25764963 0.0684764385</leafValues></_>
        <_>
          <internalNodes>0 -1 372 -0.0267520398</internalNodes>
          <leafValues>0.871733248 -0.0241590496</leafValues></_>
        <_>
          <internalNodes>0 -1 373 -0.00483869296</internalNodes>
          <leafValues>-0.681979299 0.0352485441</leafValues></_>
        <_>
          <internalNodes>0 -1 374 -0.0162453316</internalNodes>
          <leafValues>0.659798861 -0.0306154657</leafValues></_>
        <_>
          <internalNodes>0 -1 375 -0.220579237</internalNodes>
          <leafValues>-0.6097489 0.0339061096</leafValues></_>
        <_>
          <internalNodes>0 -1 376 0.0455317721</internalNodes>
          <leafValues>0.0406838693 -0.394031644</leafValues></_>
        <_>
          <internalNodes>0 -1 377 -0.0056824428</internalNodes>
          <leafValues>0.148723349 -0.118973181</leafValues></_>
        <_>
          <internalNodes>0 -1 378 0.0702358633</internalNodes>
          <leafValues>0.0639270842 -0.311027437</leafValues></_>
        <_>
          <internalNodes>0 -1 379 0.00327274203</internalNodes>
          <leafValues>-0.0769450739 0.300208479</leafValues></_>
        <_>
          <internalNodes>0 -1 380 -0.00371768791</internalNodes>
          <leafValues>-0.217868239 0.0957389474</leafValues></_>
        <_>
          <internalNodes>0 -1 381 0.0164103247</internalNodes>
          <leafValues>-0.0231383834 0.912827671</leafValues></_>
        <_>
          <internalNodes>0 -1 382 -0.0185209289</internalNodes>
          <leafValues>-0.329801619 0.0635751858</leafValues></_>
        <_>
          <internalNodes>0 -1 383 0.00069817726</internalNodes>
          <leafValues>-0.096563369 0.206701934</leafValues></_>
        <_>
          <internalNodes>0 -1 384 0.0341076478</internalNodes>
          <leafValues>0.0446204543 -0.438642085</leafValues></_>
        <_>
          <internalNodes>0 -1 385 -0.00666692108</internalNodes>
          <leafValues>0.34637621 -0.0579199567</leafValues></_>
        <_>
          <internalNodes>0 -1 386 0.000484340242</internalNodes>
          <leafValues>-0.105294958 0.2150383</leafValues></_>
        <_>
          <internalNodes>0 -1 297 -0.000430997083</internalNodes>
          <leafValues>-0.266154408 0.0840503499</leafValues></_>
        <_>
          <internalNodes>0 -1 387 -0.000933373347</internalNodes>
          <leafValues>0.171022207 -0.123402864</leafValues></_>
        <_>
          <internalNodes>0 -1 388 0.00447254349</internalNodes>
          <leafValues>-0.0310099721 0.589904487</leafValues></_>
        <_>
          <internalNodes>0 -1 389 0.0466850176</internalNodes>
          <leafValues>0.0359248221 -0.514713049</leafValues></_>
        <_>
          <internalNodes>0 -1 390 0.07278236</internalNodes>
          <leafValues>-0.0271406136 0.812283218</leafValues></_>
        <_>
          <internalNodes>0 -1 391 -0.00150270108</internalNodes>
          <leafValues>0.176795214 -0.0953231975</leafValues></_>
        <_>
          <internalNodes>0 -1 392 0.00145475473</internalNodes>
          <leafValues>0.134794354 -0.15132004</leafValues></_>
        <_>
          <internalNodes>0 -1 306 0.00677739084</internalNodes>
          <leafValues>-0.0601310693 0.311587065</leafValues></_>
        <_>
          <internalNodes>0 -1 393 -0.0280711539</internalNodes>
          <leafValues>0.153410718 -0.131001696</leafValues></_>
        <_>
          <internalNodes>0 -1 394 0.181091607</internalNodes>
          <leafValues>-0.0234027598 0.817954719</leafValues></_>
        <_>
          <internalNodes>0 -1 395 -0.0970705226</internalNodes>
          <leafValues>0.31674242 -0.0665298104</leafValues></_>
        <_>
          <internalNodes>0 -1 396 0.00074803672</internalNodes>
          <leafValues>-0.114474617 0.22350806</leafValues></_>
        <_>
          <internalNodes>0 -1 397 -0.00190127117</internalNodes>
          <leafValues>0.181734905 -0.1108853</leafValues></_>
        <_>
          <internalNodes>0 -1 398 -0.00246956316</internalNodes>
          <leafValues>0.132919416 -0.141630158</leafValues></_>
        <_>
          <internalNodes>0 -1 399 0.000148051418</internalNodes>
          <leafValues>0.070138067 -0.279137552</leafValues></_>
        <_>
          <internalNodes>0 -1 400 -0.00416908599</internalNodes>
          <leafValues>0.382896841 -0.0466302633</leafValues></_>
        <_>
          <internalNodes>0 -1 401 -0.000468631391</internalNodes>
          <leafValues>-0.205227479 0.0965492725</leafValues></_>
        <_>
          <internalNodes>0 -1 402 -1.01743763e-05</internalNodes>
          <leafValues>0.1086687 -0.151838556</leafValues></_>
        <_>
          <internalNodes>0 -1 403 0.00352242659</internalNodes>
          <leafValues>0.0473527312 -0.437370002</leafValues></_>
        <_>
          <internalNodes>0 -1 404 -0.00651101209</internalNodes>
          <leafValues>0.288864642 -0.0665329397</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.000593001314</internalNodes>
          <leafValues>-0.326078445 0.0604432821</leafValues></_>
        <_>
          <internalNodes>0 -1 405 -0.0583132505</internalNodes>
          <leafValues>0.512252986 -0.0381064713</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.018958129</internalNodes>
          <leafValues>-0.0198366269 0.876287937</leafValues></_>
        <_>
          <internalNodes>0 -1 406 0.149921179</internalNodes>
          <leafValues>0.0288807619 -0.785378397</leafValues></_>
        <_>
          <internalNodes>0 -1 407 0.00113116193</internalNodes>
          <leafValues>-0.0861816108 0.217065126</leafValues></_>
        <_>
          <internalNodes>0 -1 408 7.36143847e-05</internalNodes>
          <leafValues>0.102213793 -0.187901497</leafValues></_>
        <_>
          <internalNodes>0 -1 409 -0.00140957651</internalNodes>
          <leafValues>0.207470074 -0.105182193</leafValues></_>
        <_>
          <internalNodes>0 -1 410 0.000450420368</internalNodes>
          <leafValues>0.0515990667 -0.404319912</leafValues></_>
        <_>
          <internalNodes>0 -1 411 -0.00665069139</internalNodes>
          <leafValues>0.287201375 -0.0672173873</leafValues></_>
        <_>
          <internalNodes>0 -1 412 0.000519502093</internalNodes>
          <leafValues>-0.118041977 0.187021405</leafValues></_>
        <_>
          <internalNodes>0 -1 409 0.00124816434</internalNodes>
          <leafValues>-0.125780746 0.168604136</leafValues></_>
        <_>
          <internalNodes>0 -1 413 -0.00348240556</internalNodes>
          <leafValues>0.556408703 -0.0353957862</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.00178368529</internalNodes>
          <leafValues>-0.446704686 0.0440943539</leafValues></_>
        <_>
          <internalNodes>0 -1 414 0.307908863</internalNodes>
          <leafValues>0.0154674426 -0.966938198</leafValues></_>
        <_>
          <internalNodes>0 -1 415 -0.00787277054</internalNodes>
          <leafValues>0.274423987 -0.0718459934</leafValues></_>
        <_>
          <internalNodes>0 -1 416 0.0759044737</internalNodes>
          <leafValues>0.0421208702 -0.497247964</leafValues></_>
        <_>
          <internalNodes>0 -1 417 0.0986522138</internalNodes>
          <leafValues>0.0316894799 -0.529286861</leafValues></_>
        <_>
          <internalNodes>0 -1 418 0.000941959559</internalNodes>
          <leafValues>-0.095452778 0.197868511</leafValues></_>
        <_>
          <internalNodes>0 -1 419 0.00203284551</internalNodes>
          <leafValues>-0.0375420339 0.447722673</leafValues></_>
        <_>
          <internalNodes>0 -1 420 0.0706150979</internalNodes>
          <leafValues>0.027081348 -0.736506939</leafValues></_>
        <_>
          <internalNodes>0 -1 421 0.00160774076</internalNodes>
          <leafValues>-0.0823130533 0.217108041</leafValues></_>
        <_>
          <internalNodes>0 -1 421 -0.000501889677</internalNodes>
          <leafValues>0.222125173 -0.108079471</leafValues></_>
        <_>
          <internalNodes>0 -1 422 -0.227678686</internalNodes>
          <leafValues>-0.522924066 0.0367627852</leafValues></_>
        <_>
          <internalNodes>0 -1 423 -0.000191758299</internalNodes>
          <leafValues>-0.325640917 0.0567691252</leafValues></_>
        <_>
          <internalNodes>0 -1 424 -0.00131475017</internalNodes>
          <leafValues>0.16115576 -0.114778064</leafValues></_>
        <_>
          <internalNodes>0 -1 425 0.00266395509</internalNodes>
          <leafValues>0.0562663563 -0.31557709</leafValues></_>
        <_>
          <internalNodes>0 -1 426 0.00149774877</internalNodes>
          <leafValues>-0.0617591552 0.286692321</leafValues></_>
        <_>
          <internalNodes>0 -1 427 -0.0845763013</internalNodes>
          <leafValues>0.858807504 -0.0210949183</leafValues></_>
        <_>
          <internalNodes>0 -1 428 0.00167386676</internalNodes>
          <leafValues>-0.0826934054 0.206368491</leafValues></_>
        <_>
          <internalNodes>0 -1 429 0.00593036972</internalNodes>
          <leafValues>0.0324358009 -0.62160641</leafValues></_>
        <_>
          <internalNodes>0 -1 430 -0.000431943103</internalNodes>
          <leafValues>-0.359739453 0.0459312983</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.00044628157</internalNodes>
          <leafValues>0.154114112 -0.117368944</leafValues></_>
        <_>
          <internalNodes>0 -1 431 0.00856560282</internalNodes>
          <leafValues>0.0720617324 -0.273677766</leafValues></_>
        <_>
          <internalNodes>0 -1 432 0.0181456879</internalNodes>
          <leafValues>-0.0337899439 0.578651726</leafValues></_>
        <_>
          <internalNodes>0 -1 433 -0.0487556346</internalNodes>
          <leafValues>-0.47357139 0.0439227857</leafValues></_>
        <_>
          <internalNodes>0 -1 434 0.00782347377</internalNodes>
          <leafValues>-0.0690599754 0.298375219</leafValues></_>
        <_>
          <internalNodes>0 -1 435 -0.00131818245</internalNodes>
          <leafValues>0.229769334 -0.0863522068</leafValues></_>
        <_>
          <internalNodes>0 -1 436 0.00473312102</internalNodes>
          <leafValues>0.029886039 -0.678575158</leafValues></_>
        <_>
          <internalNodes>0 -1 437 -0.00461285841</internalNodes>
          <leafValues>0.259299994 -0.0722258762</leafValues></_>
        <_>
          <internalNodes>0 -1 438 0.00180632295</internalNodes>
          <leafValues>-0.114105552 0.15647392</leafValues></_>
        <_>
          <internalNodes>0 -1 439 -0.00421295268</internalNodes>
          <leafValues>0.326886982 -0.0632184148</leafValues></_>
        <_>
          <internalNodes>0 -1 440 -0.0475676209</internalNodes>
          <leafValues>-0.290810972 0.0740623251</leafValues></_>
        <_>
          <internalNodes>0 -1 441 -0.000550744706</internalNodes>
          <leafValues>0.170116335 -0.114718832</leafValues></_>
        <_>
          <internalNodes>0 -1 442 0.00195527286</internalNodes>
          <leafValues>-0.189309672 0.111680947</leafValues></_>
        <_>
          <internalNodes>0 -1 443 -0.00254305382</internalNodes>
          <leafValues>0.333137095 -0.0572825521</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.000374020659</internalNodes>
          <leafValues>-0.46137327 0.0459199697</leafValues></_>
        <_>
          <internalNodes>0 -1 12 -0.00378847728</internalNodes>
          <leafValues>-0.595614016 0.0280056559</leafValues></_>
        <_>
          <internalNodes>0 -1 444 0.0274325982</internalNodes>
          <leafValues>-0.0266943872 0.810251296</leafValues></_>
        <_>
          <internalNodes>0 -1 445 9.15374403e-05</internalNodes>
          <leafValues>0.106382824 -0.168829918</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.00010218918</internalNodes>
          <leafValues>-0.208121404 0.0870296508</leafValues></_>
        <_>
          <internalNodes>0 -1 446 0.00203295052</internalNodes>
          <leafValues>-0.0281576812 0.673663616</leafValues></_>
        <_>
          <internalNodes>0 -1 447 0.0010007401</internalNodes>
          <leafValues>-0.0759706423 0.221832275</leafValues></_>
        <_>
          <internalNodes>0 -1 448 0.0026524202</internalNodes>
          <leafValues>0.0603776611 -0.286932647</leafValues></_>
        <_>
          <internalNodes>0 -1 449 -0.000858857529</internalNodes>
          <leafValues>0.219659165 -0.0802731663</leafValues></_>
        <_>
          <internalNodes>0 -1 450 -0.0089244917</internalNodes>
          <leafValues>0.363657236 -0.0495079197</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>6 5 13 9 -1.</_>
        <_>6 8 13 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 7 10 4 -1.</_>
        <_>23 7 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 10 8 -1.</_>
        <_>6 4 5 8 2.</_>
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
        <_>12 6 3 12 -1.</_>
        <_>12 10 3 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 0 7 8 -1.</_>
        <_>15 4 7 4 2.</_>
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
        <_>12 4 3 5 -1.</_>
        <_>13 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 14 6 -1.</_>
        <_>7 16 14 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 18 9 -1.</_>
        <_>5 13 18 3 3.</_>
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
        <_>2 6 24 15 -1.</_>
        <_>10 6 8 15 3.</_>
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
        <_>11 1 9 12 -1.</_>
        <_>11 5 9 4 3.</_>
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
        <_>11 5 3 3 -1.</_>
        <_>12 5 1 3 3.</_>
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
        <_>18 12 10 1 -1.</_>
        <_>23 12 5 1 2.</_>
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
        <_>15 3 3 10 -1.</_>
        <_>16 3 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 12 6 -1.</_>
        <_>8 18 12 2 3.</_>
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
        <_>2 10 21 6 -1.</_>
        <_>2 12 21 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 19 6 -1.</_>
        <_>0 3 19 3 2.</_>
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
        <_>13 8 2 3 -1.</_>
        <_>14 8 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 15 4 -1.</_>
        <_>6 2 15 2 2.</_>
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
        <_>7 2 12 12 -1.</_>
        <_>7 6 12 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 18 5 -1.</_>
        <_>6 6 6 5 3.</_>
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
        <_>11 8 5 9 -1.</_>
        <_>11 11 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 7 21 5 -1.</_>
        <_>14 7 7 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 13 18 6 -1.</_>
        <_>4 15 18 2 3.</_>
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
        <_>6 8 6 2 -1.</_>
        <_>8 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 11 2 1 -1.</_>
        <_>16 11 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 3 17 -1.</_>
        <_>2 3 1 17 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 18 7 6 -1.</_>
        <_>11 20 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 15 12 6 -1.</_>
        <_>6 17 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 3 2 -1.</_>
        <_>14 5 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 14 6 -1.</_>
        <_>8 5 14 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 16 12 -1.</_>
        <_>6 11 16 4 3.</_>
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
        <_>6 21 10 2 -1.</_>
        <_>6 22 10 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 13 9 -1.</_>
        <_>10 11 13 3 3.</_>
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
        <_>16 9 6 1 -1.</_>
        <_>18 9 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 3 2 -1.</_>
        <_>16 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 8 4 -1.</_>
        <_>1 11 4 2 2.</_>
        <_>5 13 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 10 4 -1.</_>
        <_>5 8 5 4 2.</_>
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
        <_>4 2 20 22 -1.</_>
        <_>4 13 20 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 4 6 8 -1.</_>
        <_>24 4 2 8 3.</_>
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
        <_>17 8 5 8 -1.</_>
        <_>17 12 5 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 22 11 2 -1.</_>
        <_>8 23 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 22 5 2 -1.</_>
        <_>1 23 5 1 2.</_>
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
        <_>7 22 16 2 -1.</_>
        <_>15 22 8 2 2.</_>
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
        <_>3 17 23 6 -1.</_>
        <_>3 20 23 3 2.</_>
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
        <_>0 3 27 8 -1.</_>
        <_>9 3 9 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 8 3 -1.</_>
        <_>5 11 4 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 4 12 20 -1.</_>
        <_>12 4 6 20 2.</_>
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
        <_>13 8 2 2 -1.</_>
        <_>13 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 3 2 -1.</_>
        <_>14 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 18 11 -1.</_>
        <_>15 8 6 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 3 6 -1.</_>
        <_>12 14 3 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 16 7 3 -1.</_>
        <_>12 17 7 1 3.</_>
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
        <_>6 14 4 8 -1.</_>
        <_>8 14 2 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 2 8 -1.</_>
        <_>26 5 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 4 12 1 -1.</_>
        <_>20 4 4 1 3.</_>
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
        <_>0 9 2 8 -1.</_>
        <_>1 9 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 3 11 12 -1.</_>
        <_>10 7 11 4 3.</_>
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
        <_>14 9 2 1 -1.</_>
        <_>15 9 1 1 2.</_>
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
        <_>17 8 3 3 -1.</_>
        <_>17 9 3 1 3.</_>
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
        <_>26 7 2 8 -1.</_>
        <_>27 7 1 8 2.</_>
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
        <_>5 0 8 10 -1.</_>
        <_>5 5 8 5 2.</_>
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
        <_>10 7 3 4 -1.</_>
        <_>11 7 1 4 3.</_>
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
        <_>10 7 3 7 -1.</_>
        <_>11 7 1 7 3.</_>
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
        <_>0 8 24 2 -1.</_>
        <_>8 8 8 2 3.</_>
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
        <_>25 22 1 2 -1.</_>
        <_>25 23 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 8 20 9 -1.</_>
        <_>7 11 20 3 3.</_>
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
        <_>19 9 4 6 -1.</_>
        <_>19 11 4 2 3.</_>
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
        <_>13 1 3 13 -1.</_>
        <_>14 1 1 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 26 24 -1.</_>
        <_>0 12 26 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 6 20 -1.</_>
        <_>12 10 6 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 8 6 14 -1.</_>
        <_>18 8 2 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 4 9 -1.</_>
        <_>10 11 4 3 3.</_>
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
        <_>16 10 3 2 -1.</_>
        <_>17 10 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 8 20 2 -1.</_>
        <_>6 9 20 1 2.</_>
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
        <_>11 8 6 10 -1.</_>
        <_>11 13 6 5 2.</_>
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
        <_>2 15 12 4 -1.</_>
        <_>2 15 6 2 2.</_>
        <_>8 17 6 2 2.</_>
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
        <_>5 20 18 3 -1.</_>
        <_>5 21 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 2 10 6 -1.</_>
        <_>18 2 5 3 2.</_>
        <_>23 5 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 9 12 7 -1.</_>
        <_>8 9 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 20 6 -1.</_>
        <_>3 4 20 2 3.</_>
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
        <_>13 4 3 3 -1.</_>
        <_>14 4 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 7 7 6 -1.</_>
        <_>9 9 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 16 1 -1.</_>
        <_>8 9 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 13 8 4 -1.</_>
        <_>20 13 4 2 2.</_>
        <_>24 15 4 2 2.</_>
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
        <_>26 21 1 3 -1.</_>
        <_>26 22 1 1 3.</_>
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
        <_>24 3 3 11 -1.</_>
        <_>25 3 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 13 6 3 -1.</_>
        <_>4 13 2 3 3.</_>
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
        <_>24 1 4 9 -1.</_>
        <_>24 4 4 3 3.</_>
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
        <_>11 8 16 6 -1.</_>
        <_>19 8 8 6 2.</_>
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
        <_>4 0 18 2 -1.</_>
        <_>4 1 18 1 2.</_>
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
        <_>9 9 12 3 -1.</_>
        <_>9 10 12 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 20 17 4 -1.</_>
        <_>5 22 17 2 2.</_>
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
        <_>7 9 6 12 -1.</_>
        <_>7 9 3 6 2.</_>
        <_>10 15 3 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 0 19 6 -1.</_>
        <_>9 2 19 2 3.</_>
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
        <_>1 13 4 4 -1.</_>
        <_>1 13 2 2 2.</_>
        <_>3 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 22 3 2 -1.</_>
        <_>7 22 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 12 8 -1.</_>
        <_>0 19 12 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 16 17 3 -1.</_>
        <_>3 17 17 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 5 12 8 -1.</_>
        <_>8 9 12 4 2.</_>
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
        <_>8 3 5 12 -1.</_>
        <_>8 7 5 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 18 10 -1.</_>
        <_>5 19 18 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 9 4 1 -1.</_>
        <_>13 9 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 15 5 -1.</_>
        <_>14 5 5 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 6 6 6 -1.</_>
        <_>12 6 2 6 3.</_>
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
        <_>0 7 27 14 -1.</_>
        <_>0 14 27 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 4 24 -1.</_>
        <_>11 8 4 8 3.</_>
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
        <_>17 11 2 4 -1.</_>
        <_>18 11 1 4 2.</_>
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
        <_>7 7 21 1 -1.</_>
        <_>14 7 7 1 3.</_>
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
        <_>26 3 2 2 -1.</_>
        <_>26 4 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 19 9 -1.</_>
        <_>4 11 19 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 6 18 18 -1.</_>
        <_>11 6 6 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 7 6 2 -1.</_>
        <_>14 7 3 1 2.</_>
        <_>17 8 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 25 15 -1.</_>
        <_>3 7 25 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 2 4 -1.</_>
        <_>15 16 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 5 14 -1.</_>
        <_>23 7 5 7 2.</_>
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
        <_>7 18 16 6 -1.</_>
        <_>7 20 16 2 3.</_>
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
        <_>12 0 3 8 -1.</_>
        <_>12 4 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 20 10 3 -1.</_>
        <_>6 21 10 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 0 3 5 -1.</_>
        <_>17 0 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 12 4 7 -1.</_>
        <_>26 12 2 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 11 1 2 -1.</_>
        <_>21 12 1 1 2.</_>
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
        <_>17 9 6 2 -1.</_>
        <_>20 9 3 2 2.</_>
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
        <_>0 20 2 2 -1.</_>
        <_>0 21 2 1 2.</_>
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
        <_>25 0 2 1 -1.</_>
        <_>26 0 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 6 6 -1.</_>
        <_>3 12 2 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 16 24 6 -1.</_>
        <_>1 18 24 2 3.</_>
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
        <_>14 5 2 10 -1.</_>
        <_>15 5 1 10 2.</_>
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
        <_>6 11 1 2 -1.</_>
        <_>6 12 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 7 13 6 -1.</_>
        <_>8 9 13 2 3.</_>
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
        <_>11 4 6 11 -1.</_>
        <_>13 4 2 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 1 12 -1.</_>
        <_>15 10 1 4 3.</_>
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
        <_>17 4 4 8 -1.</_>
        <_>17 8 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 4 6 6 -1.</_>
        <_>13 7 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 11 3 3 -1.</_>
        <_>20 12 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 5 4 5 -1.</_>
        <_>15 5 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 18 18 3 -1.</_>
        <_>5 19 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 4 10 -1.</_>
        <_>6 3 2 5 2.</_>
        <_>8 8 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 4 3 4 -1.</_>
        <_>11 4 1 4 3.</_>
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
        <_>9 17 18 3 -1.</_>
        <_>9 18 18 1 3.</_>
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
        <_>9 3 9 6 -1.</_>
        <_>9 5 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 27 9 -1.</_>
        <_>0 5 27 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 16 4 -1.</_>
        <_>6 9 16 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 2 4 -1.</_>
        <_>16 6 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 14 12 4 -1.</_>
        <_>15 14 6 2 2.</_>
        <_>21 16 6 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 22 3 2 -1.</_>
        <_>20 22 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 3 2 -1.</_>
        <_>8 10 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 20 2 4 -1.</_>
        <_>2 20 1 4 2.</_>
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
        <_>4 3 20 21 -1.</_>
        <_>14 3 10 21 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 18 2 -1.</_>
        <_>4 21 9 1 2.</_>
        <_>13 22 9 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 0 2 6 -1.</_>
        <_>11 2 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 3 7 -1.</_>
        <_>10 8 1 7 3.</_>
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
        <_>0 3 1 20 -1.</_>
        <_>0 13 1 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 0 6 9 -1.</_>
        <_>21 3 6 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 7 18 -1.</_>
        <_>8 15 7 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 26 6 -1.</_>
        <_>2 4 26 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 3 3 4 -1.</_>
        <_>18 3 1 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 3 12 8 -1.</_>
        <_>16 3 4 8 3.</_>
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
        <_>2 14 6 5 -1.</_>
        <_>4 14 2 5 3.</_>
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
        <_>2 12 24 3 -1.</_>
        <_>2 13 24 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 2 3 18 -1.</_>
        <_>25 2 1 18 3.</_>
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
        <_>8 12 13 2 -1.</_>
        <_>8 13 13 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 12 3 -1.</_>
        <_>22 9 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 9 6 14 -1.</_>
        <_>20 9 2 14 3.</_>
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
        <_>25 22 2 1 -1.</_>
        <_>26 22 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 9 3 8 -1.</_>
        <_>24 9 1 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 7 6 -1.</_>
        <_>8 4 7 2 3.</_>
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
        <_>3 8 8 8 -1.</_>
        <_>3 8 4 4 2.</_>
        <_>7 12 4 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 6 16 1 -1.</_>
        <_>20 6 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 10 2 1 -1.</_>
        <_>13 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 3 7 -1.</_>
        <_>2 6 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 4 10 -1.</_>
        <_>18 19 4 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 9 12 8 -1.</_>
        <_>14 9 6 4 2.</_>
        <_>20 13 6 4 2.</_>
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
        <_>24 6 3 10 -1.</_>
        <_>25 6 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 5 6 -1.</_>
        <_>8 8 5 2 3.</_>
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
        <_>14 5 4 9 -1.</_>
        <_>14 8 4 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 9 14 9 -1.</_>
        <_>9 12 14 3 3.</_>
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
        <_>6 11 4 1 -1.</_>
        <_>8 11 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 13 4 5 -1.</_>
        <_>2 13 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 12 8 -1.</_>
        <_>20 15 4 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 6 5 -1.</_>
        <_>5 10 3 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 12 12 5 -1.</_>
        <_>12 12 6 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 14 7 3 -1.</_>
        <_>9 15 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 11 2 2 -1.</_>
        <_>19 12 2 1 2.</_>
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
        <_>8 10 3 5 -1.</_>
        <_>9 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 6 1 -1.</_>
        <_>2 15 2 1 3.</_>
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
        <_>8 9 2 4 -1.</_>
        <_>8 11 2 2 2.</_>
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
        <_>1 20 22 2 -1.</_>
        <_>1 21 22 1 2.</_>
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
        <_>0 22 2 2 -1.</_>
        <_>1 22 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 13 4 4 -1.</_>
        <_>24 13 2 2 2.</_>
        <_>26 15 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 21 1 3 -1.</_>
        <_>24 22 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 5 9 -1.</_>
        <_>11 6 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 2 13 9 -1.</_>
        <_>8 5 13 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 6 8 -1.</_>
        <_>8 14 3 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 22 2 1 -1.</_>
        <_>14 22 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 18 8 4 -1.</_>
        <_>14 18 4 2 2.</_>
        <_>18 20 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 4 2 12 -1.</_>
        <_>1 4 1 6 2.</_>
        <_>2 10 1 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 0 14 2 -1.</_>
        <_>5 0 7 1 2.</_>
        <_>12 1 7 1 2.</_>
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
        <_>4 2 22 6 -1.</_>
        <_>4 5 22 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 2 6 -1.</_>
        <_>20 8 1 3 2.</_>
        <_>21 11 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 3 12 -1.</_>
        <_>0 7 3 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 5 3 -1.</_>
        <_>0 5 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 15 3 9 -1.</_>
        <_>16 15 1 9 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 2 6 -1.</_>
        <_>9 10 2 2 3.</_>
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
        <_>2 17 26 6 -1.</_>
        <_>2 20 26 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 19 10 2 -1.</_>
        <_>11 20 10 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 13 20 -1.</_>
        <_>14 14 13 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 6 3 9 -1.</_>
        <_>16 6 1 9 3.</_>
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
        <_>13 11 1 8 -1.</_>
        <_>13 15 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 3 4 -1.</_>
        <_>12 16 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 9 18 -1.</_>
        <_>0 12 9 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 24 2 -1.</_>
        <_>4 1 24 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 4 3 16 -1.</_>
        <_>11 12 3 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 3 2 8 -1.</_>
        <_>9 7 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 2 11 -1.</_>
        <_>19 10 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 19 2 1 -1.</_>
        <_>19 19 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 19 2 -1.</_>
        <_>6 8 19 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 7 4 6 -1.</_>
        <_>11 9 4 2 3.</_>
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
        <_>4 11 18 12 -1.</_>
        <_>13 11 9 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 19 2 3 -1.</_>
        <_>1 20 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 19 7 3 -1.</_>
        <_>13 20 7 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 11 27 12 -1.</_>
        <_>0 15 27 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 5 2 8 -1.</_>
        <_>24 5 1 4 2.</_>
        <_>25 9 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 4 10 2 -1.</_>
        <_>7 5 10 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 6 25 2 -1.</_>
        <_>3 7 25 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 8 16 2 -1.</_>
        <_>4 9 16 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 7 1 9 -1.</_>
        <_>6 10 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 21 16 2 -1.</_>
        <_>9 21 8 1 2.</_>
        <_>17 22 8 1 2.</_>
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
        <_>6 22 16 1 -1.</_>
        <_>14 22 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 0 6 17 -1.</_>
        <_>4 0 2 17 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 21 15 -1.</_>
        <_>7 5 7 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 8 10 15 -1.</_>
        <_>10 13 10 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 12 1 2 -1.</_>
        <_>13 13 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 12 28 4 -1.</_>
        <_>0 14 28 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 8 3 3 -1.</_>
        <_>25 9 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 14 3 3 -1.</_>
        <_>26 14 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 6 4 -1.</_>
        <_>2 18 2 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 14 15 2 -1.</_>
        <_>12 15 15 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 2 6 -1.</_>
        <_>18 16 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 10 7 12 -1.</_>
        <_>18 14 7 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 14 15 6 -1.</_>
        <_>11 14 5 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 14 28 6 -1.</_>
        <_>0 17 28 3 2.</_>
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
        <_>1 7 3 14 -1.</_>
        <_>2 7 1 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 8 9 1 -1.</_>
        <_>15 8 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 1 8 -1.</_>
        <_>15 12 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 23 3 1 -1.</_>
        <_>4 23 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 3 2 -1.</_>
        <_>16 13 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 20 12 3 -1.</_>
        <_>11 21 12 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 21 2 2 -1.</_>
        <_>25 21 1 1 2.</_>
        <_>26 22 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 8 2 -1.</_>
        <_>9 16 4 1 2.</_>
        <_>13 17 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 4 6 -1.</_>
        <_>8 7 4 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 12 1 8 -1.</_>
        <_>14 16 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 6 1 -1.</_>
        <_>12 6 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 18 1 -1.</_>
        <_>6 6 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 4 17 20 -1.</_>
        <_>5 14 17 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 0 3 19 -1.</_>
        <_>24 0 1 19 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 2 18 -1.</_>
        <_>1 0 1 18 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 3 3 5 -1.</_>
        <_>12 3 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 3 11 -1.</_>
        <_>17 5 1 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 9 9 -1.</_>
        <_>11 9 9 3 3.</_>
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
        <_>2 17 24 6 -1.</_>
        <_>10 17 8 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 8 2 -1.</_>
        <_>11 14 8 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 24 7 -1.</_>
        <_>9 8 8 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 18 18 -1.</_>
        <_>11 2 6 18 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 0 1 16 -1.</_>
        <_>26 8 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 8 1 2 -1.</_>
        <_>15 9 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 4 6 3 -1.</_>
        <_>14 5 6 1 3.</_>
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
        <_>7 12 18 2 -1.</_>
        <_>7 12 9 1 2.</_>
        <_>16 13 9 1 2.</_>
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
        <_>2 14 9 5 -1.</_>
        <_>5 14 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 7 6 15 -1.</_>
        <_>5 7 2 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 3 9 2 -1.</_>
        <_>5 3 3 2 3.</_>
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
        <_>24 7 3 10 -1.</_>
        <_>25 7 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 1 6 -1.</_>
        <_>0 9 1 3 2.</_>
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
        <_>15 23 12 1 -1.</_>
        <_>21 23 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 5 15 6 -1.</_>
        <_>9 5 5 6 3.</_>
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
        <_>18 4 9 15 -1.</_>
        <_>21 4 3 15 3.</_>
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
        <_>0 21 5 2 -1.</_>
        <_>0 22 5 1 2.</_>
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
        <_>6 8 3 7 -1.</_>
        <_>7 8 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 12 8 1 -1.</_>
        <_>18 12 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 3 14 -1.</_>
        <_>7 1 1 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 6 7 -1.</_>
        <_>7 2 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 5 16 2 -1.</_>
        <_>11 5 8 1 2.</_>
        <_>19 6 8 1 2.</_>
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
        <_>4 8 8 8 -1.</_>
        <_>4 12 8 4 2.</_>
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
        <_>26 7 2 3 -1.</_>
        <_>26 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 17 6 5 -1.</_>
        <_>3 17 2 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 5 18 18 -1.</_>
        <_>10 5 9 9 2.</_>
        <_>19 14 9 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 8 14 -1.</_>
        <_>0 9 4 7 2.</_>
        <_>4 16 4 7 2.</_>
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
        <_>4 10 24 14 -1.</_>
        <_>4 10 12 7 2.</_>
        <_>16 17 12 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 7 1 6 -1.</_>
        <_>4 10 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 21 20 2 -1.</_>
        <_>12 21 10 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 18 6 3 -1.</_>
        <_>3 18 2 3 3.</_>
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
        <_>11 15 8 2 -1.</_>
        <_>11 15 4 1 2.</_>
        <_>15 16 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 8 16 -1.</_>
        <_>12 4 4 16 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 15 9 3 -1.</_>
        <_>13 16 9 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 15 8 3 -1.</_>
        <_>7 16 8 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 15 4 9 -1.</_>
        <_>2 15 2 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 2 1 4 -1.</_>
        <_>13 4 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 10 12 6 -1.</_>
        <_>8 10 6 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 16 15 5 -1.</_>
        <_>14 16 5 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 6 2 10 -1.</_>
        <_>21 6 1 5 2.</_>
        <_>22 11 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 9 6 15 -1.</_>
        <_>7 14 6 5 3.</_>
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
        <_>16 12 12 12 -1.</_>
        <_>22 12 6 12 2.</_>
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
        <_>19 9 3 2 -1.</_>
        <_>19 10 3 1 2.</_>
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
        <_>1 4 15 3 -1.</_>
        <_>6 4 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 12 2 1 -1.</_>
        <_>17 12 1 1 2.</_>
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
        <_>27 17 1 6 -1.</_>
        <_>27 19 1 2 3.</_>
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
        <_>18 7 6 3 -1.</_>
        <_>18 8 6 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 20 3 -1.</_>
        <_>4 19 20 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 9 14 10 -1.</_>
        <_>8 9 7 5 2.</_>
        <_>15 14 7 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 3 14 21 -1.</_>
        <_>14 3 7 21 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 12 5 2 -1.</_>
        <_>23 13 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 13 1 2 -1.</_>
        <_>5 14 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 11 10 4 -1.</_>
        <_>4 11 5 2 2.</_>
        <_>9 13 5 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 18 1 2 -1.</_>
        <_>0 19 1 1 2.</_>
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
        <_>5 17 9 3 -1.</_>
        <_>5 18 9 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 17 3 2 -1.</_>
        <_>26 17 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 10 22 12 -1.</_>
        <_>4 14 22 4 3.</_>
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
        <_>12 10 16 14 -1.</_>
        <_>12 10 8 7 2.</_>
        <_>20 17 8 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 12 18 12 -1.</_>
        <_>2 12 9 6 2.</_>
        <_>11 18 9 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 8 2 -1.</_>
        <_>17 15 4 1 2.</_>
        <_>21 16 4 1 2.</_>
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
        <_>0 15 13 6 -1.</_>
        <_>0 18 13 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 14 10 2 -1.</_>
        <_>7 14 5 1 2.</_>
        <_>12 15 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 28 16 -1.</_>
        <_>0 1 14 8 2.</_>
        <_>14 9 14 8 2.</_>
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
        <_>0 10 25 3 -1.</_>
        <_>0 11 25 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 1 3 14 -1.</_>
        <_>8 1 1 14 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 22 10 2 -1.</_>
        <_>18 22 5 1 2.</_>
        <_>23 23 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 5 4 12 -1.</_>
        <_>20 11 4 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 0 6 7 -1.</_>
        <_>14 0 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 0 3 15 -1.</_>
        <_>14 0 1 15 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 21 2 2 -1.</_>
        <_>5 21 1 2 2.</_>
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
        <_>2 16 6 8 -1.</_>
        <_>4 16 2 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 9 9 9 -1.</_>
        <_>16 12 9 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 3 9 8 -1.</_>
        <_>9 3 3 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 4 3 -1.</_>
        <_>1 12 4 1 3.</_>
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
        <_>1 17 15 3 -1.</_>
        <_>1 18 15 1 3.</_>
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
        <_>16 14 6 3 -1.</_>
        <_>19 14 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 15 9 -1.</_>
        <_>5 17 15 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 7 2 -1.</_>
        <_>3 15 7 1 2.</_>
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
        <_>23 11 4 2 -1.</_>
        <_>25 11 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 21 8 3 -1.</_>
        <_>24 21 4 3 2.</_>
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
        <_>19 0 1 2 -1.</_>
        <_>19 1 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 6 6 4 -1.</_>
        <_>9 6 3 2 2.</_>
        <_>12 8 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 9 3 -1.</_>
        <_>2 7 9 1 3.</_>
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
        <_>2 13 20 3 -1.</_>
        <_>2 14 20 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
