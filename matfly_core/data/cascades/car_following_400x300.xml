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
    <maxWeakCount>100</maxWeakCount>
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
      <maxWeakCount>20</maxWeakCount>
      <stageThreshold>-1.25090289</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 0 -0.070529595</internalNodes>
          <leafValues>0.526627243 -0.779408395</leafValues></_>
        <_>
          <internalNodes>0 -1 1 -0.00251240353</internalNodes>
          <leafValues>0.400366366 -0.611128032</leafValues></_>
        <_>
          <internalNodes>0 -1 2 -0.00999171659</internalNodes>
          <leafValues>0.42331937 -0.460204691</leafValues></_>
        <_>
          <internalNodes>0 -1 3 -0.00407649763</internalNodes>
          <leafValues>0.574133217 -0.268853188</leafValues></_>
        <_>
          <internalNodes>0 -1 4 -0.0544038564</internalNodes>
          <leafValues>0.508609474 -0.233698353</leafValues></_>
        <_>
          <internalNodes>0 -1 5 -0.00239329645</internalNodes>
          <leafValues>0.436962038 -0.277704149</leafValues></_>
        <_>
          <internalNodes>0 -1 6 -0.00240278151</internalNodes>
          <leafValues>0.478622556 -0.226322621</leafValues></_>
        <_>
          <internalNodes>0 -1 7 -0.0881563127</internalNodes>
          <leafValues>0.793034077 -0.13425003</leafValues></_>
        <_>
          <internalNodes>0 -1 8 0.00173957669</internalNodes>
          <leafValues>-0.295246452 0.498935938</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.00159768108</internalNodes>
          <leafValues>-0.836466908 0.1347958</leafValues></_>
        <_>
          <internalNodes>0 -1 10 -0.115524992</internalNodes>
          <leafValues>0.416750997 -0.293212116</leafValues></_>
        <_>
          <internalNodes>0 -1 11 0.00610657083</internalNodes>
          <leafValues>-0.195872217 0.533692777</leafValues></_>
        <_>
          <internalNodes>0 -1 12 0.00244246144</internalNodes>
          <leafValues>-0.210502118 0.452587515</leafValues></_>
        <_>
          <internalNodes>0 -1 13 -0.00232207938</internalNodes>
          <leafValues>0.579157412 -0.162439257</leafValues></_>
        <_>
          <internalNodes>0 -1 14 -0.0190040115</internalNodes>
          <leafValues>0.473767906 -0.191390857</leafValues></_>
        <_>
          <internalNodes>0 -1 15 -0.0011600221</internalNodes>
          <leafValues>0.486094683 -0.198786691</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.00158121483</internalNodes>
          <leafValues>0.333858967 -0.319352329</leafValues></_>
        <_>
          <internalNodes>0 -1 17 0.0156219136</internalNodes>
          <leafValues>0.177627921 -0.725509584</leafValues></_>
        <_>
          <internalNodes>0 -1 18 0.114259519</internalNodes>
          <leafValues>-0.167254224 0.837625086</leafValues></_>
        <_>
          <internalNodes>0 -1 19 -0.064995259</internalNodes>
          <leafValues>0.60439229 -0.129176423</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>36</maxWeakCount>
      <stageThreshold>-1.25591791</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 20 -0.140412271</internalNodes>
          <leafValues>0.516629696 -0.763426244</leafValues></_>
        <_>
          <internalNodes>0 -1 21 0.00195168273</internalNodes>
          <leafValues>-0.4994708 0.192960113</leafValues></_>
        <_>
          <internalNodes>0 -1 22 0.00387843931</internalNodes>
          <leafValues>-0.21458976 0.581090927</leafValues></_>
        <_>
          <internalNodes>0 -1 23 0.00246686442</internalNodes>
          <leafValues>-0.250400603 0.419828057</leafValues></_>
        <_>
          <internalNodes>0 -1 24 -0.00170758693</internalNodes>
          <leafValues>0.303691894 -0.31418246</leafValues></_>
        <_>
          <internalNodes>0 -1 25 -0.00281314831</internalNodes>
          <leafValues>0.452056825 -0.208697066</leafValues></_>
        <_>
          <internalNodes>0 -1 26 -0.00838504732</internalNodes>
          <leafValues>0.277979791 -0.348911613</leafValues></_>
        <_>
          <internalNodes>0 -1 27 -0.00326840347</internalNodes>
          <leafValues>0.20968923 -0.347991258</leafValues></_>
        <_>
          <internalNodes>0 -1 28 -0.00196819287</internalNodes>
          <leafValues>0.418306977 -0.195235372</leafValues></_>
        <_>
          <internalNodes>0 -1 29 0.0015319027</internalNodes>
          <leafValues>-0.179107249 0.396778017</leafValues></_>
        <_>
          <internalNodes>0 -1 30 -0.0927532017</internalNodes>
          <leafValues>0.74457854 -0.103053384</leafValues></_>
        <_>
          <internalNodes>0 -1 31 -0.0160847753</internalNodes>
          <leafValues>0.530434668 -0.133152112</leafValues></_>
        <_>
          <internalNodes>0 -1 32 -0.00279643014</internalNodes>
          <leafValues>-0.739241481 0.10555914</leafValues></_>
        <_>
          <internalNodes>0 -1 33 -0.00723727886</internalNodes>
          <leafValues>0.303125858 -0.241526917</leafValues></_>
        <_>
          <internalNodes>0 -1 34 0.0161916316</internalNodes>
          <leafValues>-0.147224993 0.431114554</leafValues></_>
        <_>
          <internalNodes>0 -1 35 -0.00255900947</internalNodes>
          <leafValues>0.279482305 -0.230671272</leafValues></_>
        <_>
          <internalNodes>0 -1 36 -0.014568436</internalNodes>
          <leafValues>0.286804557 -0.245134145</leafValues></_>
        <_>
          <internalNodes>0 -1 37 -0.00339719583</internalNodes>
          <leafValues>0.552470028 -0.118483707</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00329033937</internalNodes>
          <leafValues>0.620023429 -0.0944096148</leafValues></_>
        <_>
          <internalNodes>0 -1 39 -0.0267902352</internalNodes>
          <leafValues>0.68917042 -0.0989198759</leafValues></_>
        <_>
          <internalNodes>0 -1 40 -0.0099224383</internalNodes>
          <leafValues>0.459645927 -0.125703931</leafValues></_>
        <_>
          <internalNodes>0 -1 41 -0.00076513784</internalNodes>
          <leafValues>0.362013936 -0.223903969</leafValues></_>
        <_>
          <internalNodes>0 -1 42 0.00128862378</internalNodes>
          <leafValues>0.0975265875 -0.616540074</leafValues></_>
        <_>
          <internalNodes>0 -1 43 0.0311111063</internalNodes>
          <leafValues>-0.133368716 0.474546969</leafValues></_>
        <_>
          <internalNodes>0 -1 44 -0.00315390574</internalNodes>
          <leafValues>0.192452088 -0.319806725</leafValues></_>
        <_>
          <internalNodes>0 -1 45 -0.0112888031</internalNodes>
          <leafValues>0.658958673 -0.0780842006</leafValues></_>
        <_>
          <internalNodes>0 -1 46 0.00517110527</internalNodes>
          <leafValues>-0.0868504047 0.568902433</leafValues></_>
        <_>
          <internalNodes>0 -1 47 -0.0276843235</internalNodes>
          <leafValues>0.342087239 -0.245712847</leafValues></_>
        <_>
          <internalNodes>0 -1 48 -0.000827568234</internalNodes>
          <leafValues>-0.633771777 0.0925697908</leafValues></_>
        <_>
          <internalNodes>0 -1 49 -0.00400002487</internalNodes>
          <leafValues>0.397152841 -0.146791726</leafValues></_>
        <_>
          <internalNodes>0 -1 50 0.00310434541</internalNodes>
          <leafValues>-0.212165281 0.273544371</leafValues></_>
        <_>
          <internalNodes>0 -1 51 -0.00217606104</internalNodes>
          <leafValues>0.431682497 -0.1470512</leafValues></_>
        <_>
          <internalNodes>0 -1 52 -0.0659552515</internalNodes>
          <leafValues>0.376827568 -0.155402884</leafValues></_>
        <_>
          <internalNodes>0 -1 53 -0.00297801034</internalNodes>
          <leafValues>0.409191847 -0.128089771</leafValues></_>
        <_>
          <internalNodes>0 -1 54 -0.0428826958</internalNodes>
          <leafValues>-0.603173614 0.0958205312</leafValues></_>
        <_>
          <internalNodes>0 -1 55 0.000292048499</internalNodes>
          <leafValues>-0.18906191 0.281420082</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>51</maxWeakCount>
      <stageThreshold>-1.22202599</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 56 0.0025009946</internalNodes>
          <leafValues>-0.783225834 -0.106598988</leafValues></_>
        <_>
          <internalNodes>0 -1 57 0.00319802482</internalNodes>
          <leafValues>-0.550420284 0.0379556604</leafValues></_>
        <_>
          <internalNodes>0 -1 58 0.0724126473</internalNodes>
          <leafValues>-0.139099434 0.694943368</leafValues></_>
        <_>
          <internalNodes>0 -1 59 -0.00261367788</internalNodes>
          <leafValues>-0.630348563 0.112870432</leafValues></_>
        <_>
          <internalNodes>0 -1 60 -0.00469356123</internalNodes>
          <leafValues>0.434803098 -0.10402441</leafValues></_>
        <_>
          <internalNodes>0 -1 61 -0.00470815226</internalNodes>
          <leafValues>0.272533238 -0.218688294</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.0112228822</internalNodes>
          <leafValues>0.349653363 -0.163167298</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.00142162864</internalNodes>
          <leafValues>-0.479807347 0.134000391</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.00117535994</internalNodes>
          <leafValues>-0.131611943 0.438043386</leafValues></_>
        <_>
          <internalNodes>0 -1 65 -0.00283268327</internalNodes>
          <leafValues>0.40019083 -0.140527412</leafValues></_>
        <_>
          <internalNodes>0 -1 66 0.000121330078</internalNodes>
          <leafValues>0.112734914 -0.51166296</leafValues></_>
        <_>
          <internalNodes>0 -1 67 0.0059111109</internalNodes>
          <leafValues>-0.133401364 0.506919146</leafValues></_>
        <_>
          <internalNodes>0 -1 68 -0.0463178754</internalNodes>
          <leafValues>0.205880538 -0.287938952</leafValues></_>
        <_>
          <internalNodes>0 -1 69 -0.0277183466</internalNodes>
          <leafValues>0.335315377 -0.149573773</leafValues></_>
        <_>
          <internalNodes>0 -1 70 0.00242431508</internalNodes>
          <leafValues>-0.160970807 0.332050949</leafValues></_>
        <_>
          <internalNodes>0 -1 62 0.0302343331</internalNodes>
          <leafValues>-0.121044844 0.47999236</leafValues></_>
        <_>
          <internalNodes>0 -1 71 0.000110647685</internalNodes>
          <leafValues>0.123666763 -0.475434929</leafValues></_>
        <_>
          <internalNodes>0 -1 72 -0.000987368636</internalNodes>
          <leafValues>0.408087045 -0.15201129</leafValues></_>
        <_>
          <internalNodes>0 -1 73 -0.00149502326</internalNodes>
          <leafValues>0.347252399 -0.165055841</leafValues></_>
        <_>
          <internalNodes>0 -1 71 -0.000117598524</internalNodes>
          <leafValues>-0.427096784 0.121993601</leafValues></_>
        <_>
          <internalNodes>0 -1 74 -0.000942422659</internalNodes>
          <leafValues>0.45143503 -0.113484122</leafValues></_>
        <_>
          <internalNodes>0 -1 75 0.00204589125</internalNodes>
          <leafValues>-0.190220356 0.261930555</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.000991434907</internalNodes>
          <leafValues>0.347803742 -0.17125915</leafValues></_>
        <_>
          <internalNodes>0 -1 77 -0.0252831895</internalNodes>
          <leafValues>0.506428063 -0.0942627266</leafValues></_>
        <_>
          <internalNodes>0 -1 78 -0.00357136619</internalNodes>
          <leafValues>-0.563601971 0.0941162854</leafValues></_>
        <_>
          <internalNodes>0 -1 79 -0.000614351127</internalNodes>
          <leafValues>0.241751388 -0.177350193</leafValues></_>
        <_>
          <internalNodes>0 -1 80 -0.00463881064</internalNodes>
          <leafValues>0.509412348 -0.0870830491</leafValues></_>
        <_>
          <internalNodes>0 -1 81 -0.0038615095</internalNodes>
          <leafValues>0.340423018 -0.126456007</leafValues></_>
        <_>
          <internalNodes>0 -1 82 -0.00313862087</internalNodes>
          <leafValues>-0.806483567 0.0606137179</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.127965659</internalNodes>
          <leafValues>-0.0766675249 0.690923333</leafValues></_>
        <_>
          <internalNodes>0 -1 84 -0.00111487578</internalNodes>
          <leafValues>0.286719829 -0.168807104</leafValues></_>
        <_>
          <internalNodes>0 -1 85 -0.000118223252</internalNodes>
          <leafValues>-0.375318736 0.120745435</leafValues></_>
        <_>
          <internalNodes>0 -1 86 -0.0633800924</internalNodes>
          <leafValues>0.577890694 -0.0771789178</leafValues></_>
        <_>
          <internalNodes>0 -1 87 0.00231570657</internalNodes>
          <leafValues>-0.198890403 0.232435569</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.000258853543</internalNodes>
          <leafValues>0.102523096 -0.451462477</leafValues></_>
        <_>
          <internalNodes>0 -1 89 -0.010848742</internalNodes>
          <leafValues>0.359442264 -0.127709448</leafValues></_>
        <_>
          <internalNodes>0 -1 90 -0.0830928311</internalNodes>
          <leafValues>0.498091549 -0.0911877453</leafValues></_>
        <_>
          <internalNodes>0 -1 91 0.0152108259</internalNodes>
          <leafValues>-0.0618864223 0.643999219</leafValues></_>
        <_>
          <internalNodes>0 -1 92 -0.0086552985</internalNodes>
          <leafValues>0.347861826 -0.123121105</leafValues></_>
        <_>
          <internalNodes>0 -1 93 0.00362517498</internalNodes>
          <leafValues>-0.215560883 0.193174154</leafValues></_>
        <_>
          <internalNodes>0 -1 94 -0.00237131352</internalNodes>
          <leafValues>0.440900326 -0.0976016074</leafValues></_>
        <_>
          <internalNodes>0 -1 95 -0.0027885267</internalNodes>
          <leafValues>0.334440529 -0.131737038</leafValues></_>
        <_>
          <internalNodes>0 -1 96 0.0948159248</internalNodes>
          <leafValues>0.113190658 -0.397717267</leafValues></_>
        <_>
          <internalNodes>0 -1 97 -0.00485445932</internalNodes>
          <leafValues>0.134015486 -0.307433069</leafValues></_>
        <_>
          <internalNodes>0 -1 98 0.0187912807</internalNodes>
          <leafValues>-0.106080405 0.533097625</leafValues></_>
        <_>
          <internalNodes>0 -1 99 0.194601923</internalNodes>
          <leafValues>0.049581483 -0.873558581</leafValues></_>
        <_>
          <internalNodes>0 -1 100 0.00474050362</internalNodes>
          <leafValues>-0.276293188 0.14241682</leafValues></_>
        <_>
          <internalNodes>0 -1 101 -0.00228289096</internalNodes>
          <leafValues>0.465191811 -0.0858486667</leafValues></_>
        <_>
          <internalNodes>0 -1 102 0.00149071228</internalNodes>
          <leafValues>-0.175170019 0.239342272</leafValues></_>
        <_>
          <internalNodes>0 -1 103 0.00141902012</internalNodes>
          <leafValues>-0.0925359502 0.43170014</leafValues></_>
        <_>
          <internalNodes>0 -1 88 -0.000233691622</internalNodes>
          <leafValues>-0.367602944 0.11292056</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>72</maxWeakCount>
      <stageThreshold>-1.10342538</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 104 -0.175582558</internalNodes>
          <leafValues>-0.0839936584 -0.731597662</leafValues></_>
        <_>
          <internalNodes>0 -1 105 0.0184419714</internalNodes>
          <leafValues>-0.281786948 0.314526886</leafValues></_>
        <_>
          <internalNodes>0 -1 106 -0.00445203856</internalNodes>
          <leafValues>-0.914229989 0.0633999407</leafValues></_>
        <_>
          <internalNodes>0 -1 107 -0.000261164445</internalNodes>
          <leafValues>-0.538581967 0.0766825378</leafValues></_>
        <_>
          <internalNodes>0 -1 108 0.000710180146</internalNodes>
          <leafValues>-0.123770624 0.3123945</leafValues></_>
        <_>
          <internalNodes>0 -1 109 -0.00328938244</internalNodes>
          <leafValues>-0.620112538 0.0520569235</leafValues></_>
        <_>
          <internalNodes>0 -1 110 0.00104194903</internalNodes>
          <leafValues>-0.0844238773 0.546535969</leafValues></_>
        <_>
          <internalNodes>0 -1 111 0.000376601529</internalNodes>
          <leafValues>0.118132032 -0.376155406</leafValues></_>
        <_>
          <internalNodes>0 -1 112 -0.00204477855</internalNodes>
          <leafValues>0.471563131 -0.0827983618</leafValues></_>
        <_>
          <internalNodes>0 -1 16 -0.0019609686</internalNodes>
          <leafValues>0.172000527 -0.219987437</leafValues></_>
        <_>
          <internalNodes>0 -1 47 0.0166202597</internalNodes>
          <leafValues>-0.0873945504 0.530875742</leafValues></_>
        <_>
          <internalNodes>0 -1 113 -0.00160016585</internalNodes>
          <leafValues>0.222669259 -0.198880285</leafValues></_>
        <_>
          <internalNodes>0 -1 114 0.00296530267</internalNodes>
          <leafValues>-0.111410275 0.346180558</leafValues></_>
        <_>
          <internalNodes>0 -1 115 0.000529303215</internalNodes>
          <leafValues>0.0961639732 -0.412349343</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0333280638</internalNodes>
          <leafValues>0.393567711 -0.100263752</leafValues></_>
        <_>
          <internalNodes>0 -1 117 -0.00140460138</internalNodes>
          <leafValues>0.327832997 -0.115721203</leafValues></_>
        <_>
          <internalNodes>0 -1 118 -0.0105019528</internalNodes>
          <leafValues>0.124814577 -0.326002479</leafValues></_>
        <_>
          <internalNodes>0 -1 9 -0.00218580989</internalNodes>
          <leafValues>-0.848754048 0.038478449</leafValues></_>
        <_>
          <internalNodes>0 -1 119 0.11905133</internalNodes>
          <leafValues>0.0335494541 -0.812096775</leafValues></_>
        <_>
          <internalNodes>0 -1 120 0.00134720653</internalNodes>
          <leafValues>-0.131717369 0.270203978</leafValues></_>
        <_>
          <internalNodes>0 -1 121 0.0219165478</internalNodes>
          <leafValues>-0.0834240094 0.471019268</leafValues></_>
        <_>
          <internalNodes>0 -1 122 -0.00636264682</internalNodes>
          <leafValues>0.26876837 -0.12851201</leafValues></_>
        <_>
          <internalNodes>0 -1 123 -0.000308908144</internalNodes>
          <leafValues>-0.388327003 0.0840979367</leafValues></_>
        <_>
          <internalNodes>0 -1 124 0.0144950375</internalNodes>
          <leafValues>-0.138275772 0.234693453</leafValues></_>
        <_>
          <internalNodes>0 -1 125 -0.00066490157</internalNodes>
          <leafValues>0.359135032 -0.111506552</leafValues></_>
        <_>
          <internalNodes>0 -1 126 0.0169854909</internalNodes>
          <leafValues>-0.190744743 0.175439462</leafValues></_>
        <_>
          <internalNodes>0 -1 127 0.00122337078</internalNodes>
          <leafValues>-0.0958042815 0.374914259</leafValues></_>
        <_>
          <internalNodes>0 -1 128 -0.00207849452</internalNodes>
          <leafValues>-0.694409251 0.0532418713</leafValues></_>
        <_>
          <internalNodes>0 -1 129 0.000314708159</internalNodes>
          <leafValues>0.130152032 -0.235836387</leafValues></_>
        <_>
          <internalNodes>0 -1 130 -0.00495599629</internalNodes>
          <leafValues>0.408714503 -0.0784739703</leafValues></_>
        <_>
          <internalNodes>0 -1 131 -0.000439935771</internalNodes>
          <leafValues>-0.250480086 0.142719373</leafValues></_>
        <_>
          <internalNodes>0 -1 132 -0.00369255757</internalNodes>
          <leafValues>0.281922787 -0.116400048</leafValues></_>
        <_>
          <internalNodes>0 -1 133 0.090150997</internalNodes>
          <leafValues>0.0371700563 -0.823237598</leafValues></_>
        <_>
          <internalNodes>0 -1 134 -0.0471336246</internalNodes>
          <leafValues>-0.802608311 0.0275438149</leafValues></_>
        <_>
          <internalNodes>0 -1 135 -0.000412171852</internalNodes>
          <leafValues>-0.382685304 0.0754559487</leafValues></_>
        <_>
          <internalNodes>0 -1 63 -0.00460718386</internalNodes>
          <leafValues>-0.817385256 0.0338919833</leafValues></_>
        <_>
          <internalNodes>0 -1 136 0.00183930504</internalNodes>
          <leafValues>-0.0967980623 0.358082145</leafValues></_>
        <_>
          <internalNodes>0 -1 137 -0.00189758069</internalNodes>
          <leafValues>0.243005618 -0.135256499</leafValues></_>
        <_>
          <internalNodes>0 -1 138 0.00390903838</internalNodes>
          <leafValues>-0.124409698 0.316225559</leafValues></_>
        <_>
          <internalNodes>0 -1 139 -0.0269215591</internalNodes>
          <leafValues>0.295795858 -0.108400896</leafValues></_>
        <_>
          <internalNodes>0 -1 140 0.00280500716</internalNodes>
          <leafValues>-0.130560741 0.300639302</leafValues></_>
        <_>
          <internalNodes>0 -1 116 -0.0103771016</internalNodes>
          <leafValues>0.216659859 -0.163132638</leafValues></_>
        <_>
          <internalNodes>0 -1 141 -0.0189757459</internalNodes>
          <leafValues>0.16723007 -0.212207869</leafValues></_>
        <_>
          <internalNodes>0 -1 142 0.0156366266</internalNodes>
          <leafValues>-0.111179627 0.29217121</leafValues></_>
        <_>
          <internalNodes>0 -1 143 0.0225501116</internalNodes>
          <leafValues>-0.0382534713 0.82416147</leafValues></_>
        <_>
          <internalNodes>0 -1 144 -0.00144142075</internalNodes>
          <leafValues>-0.289663821 0.110605009</leafValues></_>
        <_>
          <internalNodes>0 -1 145 -0.00219148351</internalNodes>
          <leafValues>0.185288057 -0.167266741</leafValues></_>
        <_>
          <internalNodes>0 -1 146 -0.0670635104</internalNodes>
          <leafValues>0.263179213 -0.116462164</leafValues></_>
        <_>
          <internalNodes>0 -1 147 0.00188195356</internalNodes>
          <leafValues>-0.110500693 0.287988514</leafValues></_>
        <_>
          <internalNodes>0 -1 148 0.000248720113</internalNodes>
          <leafValues>0.0851733312 -0.402139753</leafValues></_>
        <_>
          <internalNodes>0 -1 62 -0.0169668905</internalNodes>
          <leafValues>0.312221944 -0.107189693</leafValues></_>
        <_>
          <internalNodes>0 -1 148 -0.00026951317</internalNodes>
          <leafValues>-0.421098232 0.0770559385</leafValues></_>
        <_>
          <internalNodes>0 -1 149 -1.07582136e-05</internalNodes>
          <leafValues>0.147057101 -0.193254396</leafValues></_>
        <_>
          <internalNodes>0 -1 150 -0.0108103836</internalNodes>
          <leafValues>0.319752067 -0.118485779</leafValues></_>
        <_>
          <internalNodes>0 -1 151 -0.00777774304</internalNodes>
          <leafValues>0.540365875 -0.059556134</leafValues></_>
        <_>
          <internalNodes>0 -1 152 -0.00381698692</internalNodes>
          <leafValues>0.161766082 -0.187043503</leafValues></_>
        <_>
          <internalNodes>0 -1 153 -0.0364163071</internalNodes>
          <leafValues>0.380693972 -0.0897401348</leafValues></_>
        <_>
          <internalNodes>0 -1 154 -0.0026108583</internalNodes>
          <leafValues>0.275686383 -0.12017598</leafValues></_>
        <_>
          <internalNodes>0 -1 155 -0.00174805406</internalNodes>
          <leafValues>0.412459046 -0.0800571218</leafValues></_>
        <_>
          <internalNodes>0 -1 156 -0.000572364253</internalNodes>
          <leafValues>0.19652845 -0.158923402</leafValues></_>
        <_>
          <internalNodes>0 -1 157 -0.0013164971</internalNodes>
          <leafValues>0.255867183 -0.110209383</leafValues></_>
        <_>
          <internalNodes>0 -1 158 -0.00113599538</internalNodes>
          <leafValues>0.467630416 -0.0665495321</leafValues></_>
        <_>
          <internalNodes>0 -1 159 0.00113866467</internalNodes>
          <leafValues>0.104820624 -0.305659771</leafValues></_>
        <_>
          <internalNodes>0 -1 160 -3.24491484e-05</internalNodes>
          <leafValues>0.113547504 -0.259947151</leafValues></_>
        <_>
          <internalNodes>0 -1 161 0.0176939983</internalNodes>
          <leafValues>-0.0555548035 0.520321608</leafValues></_>
        <_>
          <internalNodes>0 -1 162 -0.00249097263</internalNodes>
          <leafValues>0.114606887 -0.348040283</leafValues></_>
        <_>
          <internalNodes>0 -1 163 -0.000132271292</internalNodes>
          <leafValues>-0.394852638 0.069623217</leafValues></_>
        <_>
          <internalNodes>0 -1 164 -0.00177248323</internalNodes>
          <leafValues>0.264722049 -0.113558218</leafValues></_>
        <_>
          <internalNodes>0 -1 165 -0.0417026244</internalNodes>
          <leafValues>-0.309286863 0.106766284</leafValues></_>
        <_>
          <internalNodes>0 -1 166 -0.0160116889</internalNodes>
          <leafValues>0.533489347 -0.0730103031</leafValues></_>
        <_>
          <internalNodes>0 -1 167 0.00041278507</internalNodes>
          <leafValues>-0.115327552 0.247724578</leafValues></_>
        <_>
          <internalNodes>0 -1 168 0.000242502341</internalNodes>
          <leafValues>0.0672637746 -0.40876621</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>85</maxWeakCount>
      <stageThreshold>-1.10890985</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 86 0.084964633</internalNodes>
          <leafValues>-0.691776395 0.260273963</leafValues></_>
        <_>
          <internalNodes>0 -1 169 0.00111967232</internalNodes>
          <leafValues>-0.354533732 0.123139232</leafValues></_>
        <_>
          <internalNodes>0 -1 170 -0.166184932</internalNodes>
          <leafValues>-0.732556701 0.0428826362</leafValues></_>
        <_>
          <internalNodes>0 -1 171 -0.00241632713</internalNodes>
          <leafValues>0.353690803 -0.113458402</leafValues></_>
        <_>
          <internalNodes>0 -1 172 -0.000297641353</internalNodes>
          <leafValues>-0.403820634 0.0888946205</leafValues></_>
        <_>
          <internalNodes>0 -1 173 -0.00394039322</internalNodes>
          <leafValues>0.379809022 -0.0823107809</leafValues></_>
        <_>
          <internalNodes>0 -1 174 0.0270930603</internalNodes>
          <leafValues>0.0981276557 -0.364459366</leafValues></_>
        <_>
          <internalNodes>0 -1 172 0.000183745142</internalNodes>
          <leafValues>0.0814235583 -0.379687071</leafValues></_>
        <_>
          <internalNodes>0 -1 175 -0.00201869849</internalNodes>
          <leafValues>-0.524420679 0.0640632808</leafValues></_>
        <_>
          <internalNodes>0 -1 176 -0.00128823891</internalNodes>
          <leafValues>0.392956525 -0.0974310189</leafValues></_>
        <_>
          <internalNodes>0 -1 177 0.155809775</internalNodes>
          <leafValues>0.0420521684 -0.754559219</leafValues></_>
        <_>
          <internalNodes>0 -1 178 -9.04486951e-05</internalNodes>
          <leafValues>-0.316148013 0.11319185</leafValues></_>
        <_>
          <internalNodes>0 -1 179 -0.000443911995</internalNodes>
          <leafValues>0.242723629 -0.145972177</leafValues></_>
        <_>
          <internalNodes>0 -1 180 -0.0609306358</internalNodes>
          <leafValues>-0.806506276 0.038801115</leafValues></_>
        <_>
          <internalNodes>0 -1 181 -0.000681774865</internalNodes>
          <leafValues>-0.239673644 0.120786898</leafValues></_>
        <_>
          <internalNodes>0 -1 182 -0.00527940458</internalNodes>
          <leafValues>0.477653444 -0.0713266134</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.000509632053</internalNodes>
          <leafValues>0.131162494 -0.252138466</leafValues></_>
        <_>
          <internalNodes>0 -1 184 -0.697142184</internalNodes>
          <leafValues>-0.784881473 0.0364619158</leafValues></_>
        <_>
          <internalNodes>0 -1 185 0.0338661671</internalNodes>
          <leafValues>-0.0886880234 0.42974329</leafValues></_>
        <_>
          <internalNodes>0 -1 186 -0.113644719</internalNodes>
          <leafValues>-0.312697709 0.117694721</leafValues></_>
        <_>
          <internalNodes>0 -1 187 0.0113462713</internalNodes>
          <leafValues>0.0361505188 -0.799548388</leafValues></_>
        <_>
          <internalNodes>0 -1 188 0.0102816056</internalNodes>
          <leafValues>-0.0932251215 0.375277281</leafValues></_>
        <_>
          <internalNodes>0 -1 189 0.00110349758</internalNodes>
          <leafValues>-0.0807623118 0.366340905</leafValues></_>
        <_>
          <internalNodes>0 -1 190 -0.0010146288</internalNodes>
          <leafValues>-0.853110075 0.038179256</leafValues></_>
        <_>
          <internalNodes>0 -1 191 -0.00505180424</internalNodes>
          <leafValues>0.183383465 -0.149087131</leafValues></_>
        <_>
          <internalNodes>0 -1 192 -0.00905645639</internalNodes>
          <leafValues>0.442807585 -0.0654554367</leafValues></_>
        <_>
          <internalNodes>0 -1 193 -0.136522681</internalNodes>
          <leafValues>0.416394383 -0.0654392466</leafValues></_>
        <_>
          <internalNodes>0 -1 194 -0.00730605144</internalNodes>
          <leafValues>0.296213537 -0.0964661837</leafValues></_>
        <_>
          <internalNodes>0 -1 138 -0.00267254608</internalNodes>
          <leafValues>0.216838568 -0.152480766</leafValues></_>
        <_>
          <internalNodes>0 -1 195 -0.000944773317</internalNodes>
          <leafValues>0.37307179 -0.0820195824</leafValues></_>
        <_>
          <internalNodes>0 -1 196 0.00541077834</internalNodes>
          <leafValues>-0.0490547866 0.581553102</leafValues></_>
        <_>
          <internalNodes>0 -1 197 -0.214266449</internalNodes>
          <leafValues>0.37280947 -0.0735650212</leafValues></_>
        <_>
          <internalNodes>0 -1 198 0.000552694313</internalNodes>
          <leafValues>-0.142769456 0.244539931</leafValues></_>
        <_>
          <internalNodes>0 -1 199 -0.00927017536</internalNodes>
          <leafValues>0.115579508 -0.272099555</leafValues></_>
        <_>
          <internalNodes>0 -1 200 -0.000285573828</internalNodes>
          <leafValues>0.206175521 -0.148397326</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.0103137232</internalNodes>
          <leafValues>-0.0609877892 0.545898139</leafValues></_>
        <_>
          <internalNodes>0 -1 202 0.000142509496</internalNodes>
          <leafValues>0.0848712698 -0.424912065</leafValues></_>
        <_>
          <internalNodes>0 -1 202 -0.000114946903</internalNodes>
          <leafValues>-0.318980068 0.0998845249</leafValues></_>
        <_>
          <internalNodes>0 -1 203 -0.000394715607</internalNodes>
          <leafValues>0.18775928 -0.178446114</leafValues></_>
        <_>
          <internalNodes>0 -1 204 0.0634233505</internalNodes>
          <leafValues>-0.0489457734 0.747031689</leafValues></_>
        <_>
          <internalNodes>0 -1 205 -0.00463469513</internalNodes>
          <leafValues>0.275079548 -0.117029808</leafValues></_>
        <_>
          <internalNodes>0 -1 206 0.00166533189</internalNodes>
          <leafValues>-0.106687069 0.257538408</leafValues></_>
        <_>
          <internalNodes>0 -1 207 0.00285084057</internalNodes>
          <leafValues>-0.188646674 0.146075711</leafValues></_>
        <_>
          <internalNodes>0 -1 208 0.011349488</internalNodes>
          <leafValues>-0.0491537862 0.611058056</leafValues></_>
        <_>
          <internalNodes>0 -1 209 -0.0622425377</internalNodes>
          <leafValues>-0.344746083 0.0855898932</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00548724271</internalNodes>
          <leafValues>0.446718156 -0.0620629862</leafValues></_>
        <_>
          <internalNodes>0 -1 210 -0.00180282118</internalNodes>
          <leafValues>0.250995368 -0.112375252</leafValues></_>
        <_>
          <internalNodes>0 -1 211 8.71095253e-05</internalNodes>
          <leafValues>0.112499498 -0.244852379</leafValues></_>
        <_>
          <internalNodes>0 -1 212 -0.00217393157</internalNodes>
          <leafValues>0.207573041 -0.14488101</leafValues></_>
        <_>
          <internalNodes>0 -1 213 0.000245667121</internalNodes>
          <leafValues>0.075635992 -0.404504299</leafValues></_>
        <_>
          <internalNodes>0 -1 214 0.0152755901</internalNodes>
          <leafValues>-0.0743734539 0.409685075</leafValues></_>
        <_>
          <internalNodes>0 -1 215 0.0693283156</internalNodes>
          <leafValues>0.03527743 -0.868020892</leafValues></_>
        <_>
          <internalNodes>0 -1 216 0.0134560596</internalNodes>
          <leafValues>0.0370179676 -0.611662388</leafValues></_>
        <_>
          <internalNodes>0 -1 217 0.00267524226</internalNodes>
          <leafValues>-0.0801824555 0.391412467</leafValues></_>
        <_>
          <internalNodes>0 -1 218 -0.000358820544</internalNodes>
          <leafValues>-0.21959509 0.11444784</leafValues></_>
        <_>
          <internalNodes>0 -1 219 -0.00203475263</internalNodes>
          <leafValues>-0.435843408 0.0562512875</leafValues></_>
        <_>
          <internalNodes>0 -1 220 0.00902491249</internalNodes>
          <leafValues>-0.0887451321 0.273520052</leafValues></_>
        <_>
          <internalNodes>0 -1 221 -0.169111341</internalNodes>
          <leafValues>0.166636661 -0.158558309</leafValues></_>
        <_>
          <internalNodes>0 -1 222 0.0237489622</internalNodes>
          <leafValues>0.122562021 -0.234977469</leafValues></_>
        <_>
          <internalNodes>0 -1 223 -0.00767823216</internalNodes>
          <leafValues>-0.757557571 0.0339470692</leafValues></_>
        <_>
          <internalNodes>0 -1 224 -0.00693297572</internalNodes>
          <leafValues>0.336871415 -0.0826217905</leafValues></_>
        <_>
          <internalNodes>0 -1 225 0.0185789913</internalNodes>
          <leafValues>-0.105809644 0.254742563</leafValues></_>
        <_>
          <internalNodes>0 -1 226 -0.000578230713</internalNodes>
          <leafValues>0.315573007 -0.111736938</leafValues></_>
        <_>
          <internalNodes>0 -1 227 0.00161827658</internalNodes>
          <leafValues>0.0828280374 -0.32153976</leafValues></_>
        <_>
          <internalNodes>0 -1 228 -0.00772931054</internalNodes>
          <leafValues>0.38495189 -0.0633489788</leafValues></_>
        <_>
          <internalNodes>0 -1 229 0.00985278003</internalNodes>
          <leafValues>0.0971681252 -0.262895644</leafValues></_>
        <_>
          <internalNodes>0 -1 230 -0.234772831</internalNodes>
          <leafValues>-0.62716949 0.0372530855</leafValues></_>
        <_>
          <internalNodes>0 -1 231 0.0474366993</internalNodes>
          <leafValues>0.0245656446 -0.833123028</leafValues></_>
        <_>
          <internalNodes>0 -1 232 -0.00325337471</internalNodes>
          <leafValues>0.378459811 -0.0702694133</leafValues></_>
        <_>
          <internalNodes>0 -1 233 0.000740152434</internalNodes>
          <leafValues>-0.122578874 0.187445417</leafValues></_>
        <_>
          <internalNodes>0 -1 88 0.000427914551</internalNodes>
          <leafValues>0.0483759716 -0.481152833</leafValues></_>
        <_>
          <internalNodes>0 -1 234 0.000427430263</internalNodes>
          <leafValues>-0.120247759 0.193969533</leafValues></_>
        <_>
          <internalNodes>0 -1 235 0.00119759003</internalNodes>
          <leafValues>-0.144318312 0.164767072</leafValues></_>
        <_>
          <internalNodes>0 -1 236 0.00096758001</internalNodes>
          <leafValues>-0.156428531 0.204203829</leafValues></_>
        <_>
          <internalNodes>0 -1 237 -0.00989626721</internalNodes>
          <leafValues>0.241484746 -0.1071904</leafValues></_>
        <_>
          <internalNodes>0 -1 238 0.117069677</internalNodes>
          <leafValues>0.0707182363 -0.413708001</leafValues></_>
        <_>
          <internalNodes>0 -1 239 0.183450937</internalNodes>
          <leafValues>-0.0366392769 0.751536906</leafValues></_>
        <_>
          <internalNodes>0 -1 240 0.00121408072</internalNodes>
          <leafValues>-0.0921509713 0.283480108</leafValues></_>
        <_>
          <internalNodes>0 -1 241 -0.000481929164</internalNodes>
          <leafValues>0.19861035 -0.145159438</leafValues></_>
        <_>
          <internalNodes>0 -1 183 0.0116747525</internalNodes>
          <leafValues>0.0604462214 -0.428637981</leafValues></_>
        <_>
          <internalNodes>0 -1 242 -0.00154902856</internalNodes>
          <leafValues>0.516375065 -0.0575684831</leafValues></_>
        <_>
          <internalNodes>0 -1 243 0.000990106375</internalNodes>
          <leafValues>0.0669924468 -0.415736616</leafValues></_>
        <_>
          <internalNodes>0 -1 243 -0.000340161787</internalNodes>
          <leafValues>-0.257169247 0.10004057</leafValues></_>
        <_>
          <internalNodes>0 -1 244 -0.00129369902</internalNodes>
          <leafValues>0.369432479 -0.0876540467</leafValues></_>
        <_>
          <internalNodes>0 -1 245 0.00439879112</internalNodes>
          <leafValues>0.0735586584 -0.360080451</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>78</maxWeakCount>
      <stageThreshold>-0.416943848</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>0 -1 246 -0.0794611126</internalNodes>
          <leafValues>0.511335015 -0.218816817</leafValues></_>
        <_>
          <internalNodes>0 -1 247 0.000521715148</internalNodes>
          <leafValues>-0.157709479 0.255941093</leafValues></_>
        <_>
          <internalNodes>0 -1 83 0.122423291</internalNodes>
          <leafValues>-0.0779309496 0.531564891</leafValues></_>
        <_>
          <internalNodes>0 -1 248 0.00158505049</internalNodes>
          <leafValues>-0.165842414 0.19154878</leafValues></_>
        <_>
          <internalNodes>0 -1 249 0.0320059769</internalNodes>
          <leafValues>-0.0962285474 0.358296216</leafValues></_>
        <_>
          <internalNodes>0 -1 250 0.00551559683</internalNodes>
          <leafValues>0.0628197119 -0.415743321</leafValues></_>
        <_>
          <internalNodes>0 -1 251 0.0849731863</internalNodes>
          <leafValues>-0.0702626333 0.361598194</leafValues></_>
        <_>
          <internalNodes>0 -1 178 0.000333229138</internalNodes>
          <leafValues>0.0707218051 -0.455465227</leafValues></_>
        <_>
          <internalNodes>0 -1 76 -0.000434621354</internalNodes>
          <leafValues>0.232088059 -0.132338151</leafValues></_>
        <_>
          <internalNodes>0 -1 201 0.00372055708</internalNodes>
          <leafValues>-0.0708108693 0.422146678</leafValues></_>
        <_>
          <internalNodes>0 -1 38 -0.00953819696</internalNodes>
          <leafValues>0.713802397 -0.0497471429</leafValues></_>
        <_>
          <internalNodes>0 -1 252 -0.000426567189</internalNodes>
          <leafValues>0.171364695 -0.182989061</leafValues></_>
        <_>
          <internalNodes>0 -1 253 0.00126785948</internalNodes>
          <leafValues>-0.101160742 0.314019173</leafValues></_>
        <_>
          <internalNodes>0 -1 254 -0.000885750516</internalNodes>
          <leafValues>-0.660440147 0.0499782749</leafValues></_>
        <_>
          <internalNodes>0 -1 255 -0.0142353345</internalNodes>
          <leafValues>0.32363826 -0.0995230526</leafValues></_>
        <_>
          <internalNodes>0 -1 256 -0.000905767723</internalNodes>
          <leafValues>-0.212458685 0.134650886</leafValues></_>
        <_>
          <internalNodes>0 -1 257 -0.090244621</internalNodes>
          <leafValues>-0.98064816 0.0307357125</leafValues></_>
        <_>
          <internalNodes>0 -1 258 0.000181530573</internalNodes>
          <leafValues>0.0818506405 -0.332826734</leafValues></_>
        <_>
          <internalNodes>0 -1 259 0.00380876241</internalNodes>
          <leafValues>-0.0820082054 0.334084511</leafValues></_>
        <_>
          <internalNodes>0 -1 260 -0.00953997858</internalNodes>
          <leafValues>0.224450216 -0.126927912</leafValues></_>
        <_>
          <internalNodes>0 -1 261 0.0510635339</internalNodes>
          <leafValues>-0.0654526427 0.485575736</leafValues></_>
        <_>
          <internalNodes>0 -1 262 -0.00199471693</internalNodes>
          <leafValues>0.221334651 -0.145310089</leafValues></_>
        <_>
          <internalNodes>0 -1 263 -0.00159485638</internalNodes>
          <leafValues>-0.391598821 0.0736036971</leafValues></_>
        <_>
          <internalNodes>0 -1 264 0.198396608</internalNodes>
          <leafValues>-0.0463997871 0.748292625</leafValues></_>
        <_>
          <internalNodes>0 -1 265 -0.201872349</internalNodes>
          <leafValues>-0.677499712 0.0524482876</leafValues></_>
        <_>
          <internalNodes>0 -1 266 0.00040329597</internalNodes>
          <leafValues>0.0700994954 -0.346079826</leafValues></_>
        <_>
          <internalNodes>0 -1 267 0.00220753904</internalNodes>
          <leafValues>-0.0928026587 0.296819717</leafValues></_>
        <_>
          <internalNodes>0 -1 268 0.000582698733</internalNodes>
          <leafValues>-0.129798114 0.214149624</leafValues></_>
        <_>
          <internalNodes>0 -1 269 0.000683667953</internalNodes>
          <leafValues>-0.150054783 0.192010283</leafValues></_>
        <_>
          <internalNodes>0 -1 270 -0.135495931</internalNodes>
          <leafValues>-0.40883106 0.0729492828</leafValues></_>
        <_>
          <internalNodes>0 -1 271 0.00249505742</internalNodes>
          <leafValues>-0.104543328 0.282343477</leafValues></_>
        <_>
          <internalNodes>0 -1 272 -0.00395354675</internalNodes>
          <leafValues>-0.391084164 0.0638381317</leafValues></_>
        <_>
          <internalNodes>0 -1 273 0.000768426806</internalNodes>
          <leafValues>-0.0734131038 0.364802629</leafValues></_>
        <_>
          <internalNodes>0 -1 274 0.00241535809</internalNodes>
          <leafValues>0.0635686368 -0.420495361</leafValues></_>
        <_>
          <internalNodes>0 -1 275 0.00136068137</internalNodes>
          <leafValues>-0.0822198167 0.406629235</leafValues></_>
        <_>
          <internalNodes>0 -1 276 0.053843461</internalNodes>
          <leafValues>0.0569341406 -0.567842424</leafValues></_>
        <_>
          <internalNodes>0 -1 277 0.100992672</internalNodes>
          <leafValues>0.0781275183 -0.346748739</leafValues></_>
        <_>
          <internalNodes>0 -1 278 -0.00520625059</internalNodes>
          <leafValues>-0.545846164 0.042447526</leafValues></_>
        <_>
          <internalNodes>0 -1 279 -0.00197338546</internalNodes>
          <leafValues>0.120301254 -0.223192379</leafValues></_>
        <_>
          <internalNodes>0 -1 280 -0.0031051212</internalNodes>
          <leafValues>0.21405828 -0.142143503</leafValues></_>
        <_>
          <internalNodes>0 -1 281 -0.00102355238</internalNodes>
          <leafValues>-0.241817415 0.112186886</leafValues></_>
        <_>
          <internalNodes>0 -1 282 -0.00394713506</internalNodes>
          <leafValues>0.316812515 -0.103150547</leafValues></_>
        <_>
          <internalNodes>0 -1 283 -0.00242612325</internalNodes>
          <leafValues>0.247267276 -0.116233379</leafValues></_>
        <_>
          <internalNodes>0 -1 284 -0.0033840742</internalNodes>
          <leafValues>0.180662736 -0.18502444</leafValues></_>
        <_>
          <internalNodes>0 -1 285 0.0010542979</internalNodes>
          <leafValues>-0.137611717 0.244113758</leafValues></_>
        <_>
          <internalNodes>0 -1 286 -0.000159948191</internalNodes>
          <leafValues>-0.330121189 0.0881661251</leafValues></_>
        <_>
          <internalNodes>0 -1 287 -0.0147172809</internalNodes>
          <leafValues>0.694289565 -0.0476956666</leafValues></_>
        <_>
          <internalNodes>0 -1 288 -0.00567536615</internalNodes>
          <leafValues>-0.370274633 0.102313265</leafValues></_>
        <_>
          <internalNodes>0 -1 289 0.00077148329</internalNodes>
          <leafValues>-0.114827655 0.312511772</leafValues></_>
        <_>
          <internalNodes>0 -1 290 0.00133583369</internalNodes>
          <leafValues>-0.0930609778 0.349902958</leafValues></_>
        <_>
          <internalNodes>0 -1 291 -0.00175616553</internalNodes>
          <leafValues>0.255936116 -0.139644474</leafValues></_>
        <_>
          <internalNodes>0 -1 292 -0.0284042507</internalNodes>
          <leafValues>-0.528545022 0.0601738803</leafValues></_>
        <_>
          <internalNodes>0 -1 293 -0.270348191</internalNodes>
          <leafValues>0.774484634 -0.0479913168</leafValues></_>
        <_>
          <internalNodes>0 -1 294 0.00142988085</internalNodes>
          <leafValues>-0.0652712509 0.445331603</leafValues></_>
        <_>
          <internalNodes>0 -1 295 0.00145439454</internalNodes>
          <leafValues>0.0695743859 -0.462644994</leafValues></_>
        <_>
          <internalNodes>0 -1 296 -0.000618131715</internalNodes>
          <leafValues>0.310355723 -0.0924881175</leafValues></_>
        <_>
          <internalNodes>0 -1 297 0.000817126187</internalNodes>
          <leafValues>0.0815244615 -0.401724219</leafValues></_>
        <_>
          <internalNodes>0 -1 298 0.00166055805</internalNodes>
          <leafValues>-0.140261278 0.20472014</leafValues></_>
        <_>
          <internalNodes>0 -1 299 -0.000285495771</internalNodes>
          <leafValues>-0.435386062 0.060150221</leafValues></_>
        <_>
          <internalNodes>0 -1 300 0.0509288535</internalNodes>
          <leafValues>0.0310886037 -0.776299298</leafValues></_>
        <_>
          <internalNodes>0 -1 64 0.000183957265</internalNodes>
          <leafValues>-0.164445832 0.165085807</leafValues></_>
        <_>
          <internalNodes>0 -1 301 0.00189016922</internalNodes>
          <leafValues>-0.0705074966 0.356816381</leafValues></_>
        <_>
          <internalNodes>0 -1 302 -0.00239315932</internalNodes>
          <leafValues>0.18521972 -0.147112459</leafValues></_>
        <_>
          <internalNodes>0 -1 303 -0.00335195218</internalNodes>
          <leafValues>0.524499357 -0.0509643219</leafValues></_>
        <_>
          <internalNodes>0 -1 304 0.00483632647</internalNodes>
          <leafValues>-0.0517345332 0.514561534</leafValues></_>
        <_>
          <internalNodes>0 -1 305 -0.000499129994</internalNodes>
          <leafValues>0.146947429 -0.223447815</leafValues></_>
        <_>
          <internalNodes>0 -1 306 -0.00687133614</internalNodes>
          <leafValues>0.291526884 -0.10788846</leafValues></_>
        <_>
          <internalNodes>0 -1 307 -0.0230341144</internalNodes>
          <leafValues>-0.552053571 0.057614807</leafValues></_>
        <_>
          <internalNodes>0 -1 308 -0.0494328141</internalNodes>
          <leafValues>0.168821514 -0.187424272</leafValues></_>
        <_>
          <internalNodes>0 -1 309 0.0198518932</internalNodes>
          <leafValues>-0.0767532811 0.400987387</leafValues></_>
        <_>
          <internalNodes>0 -1 310 -0.0169961713</internalNodes>
          <leafValues>0.916610181 -0.03207127</leafValues></_>
        <_>
          <internalNodes>0 -1 311 -0.0261580981</internalNodes>
          <leafValues>-0.582840025 0.0608060099</leafValues></_>
        <_>
          <internalNodes>0 -1 312 -0.0324029662</internalNodes>
          <leafValues>-0.358964086 0.0684416592</leafValues></_>
        <_>
          <internalNodes>0 -1 313 0.244049653</internalNodes>
          <leafValues>0.0401073769 -0.783523083</leafValues></_>
        <_>
          <internalNodes>0 -1 314 -0.00518358778</internalNodes>
          <leafValues>0.342809349 -0.0916743577</leafValues></_>
        <_>
          <internalNodes>0 -1 315 0.000882062013</internalNodes>
          <leafValues>-0.0979145169 0.274938464</leafValues></_>
        <_>
          <internalNodes>0 -1 316 0.00296755088</internalNodes>
          <leafValues>0.0396359153 -0.719566166</leafValues></_>
        <_>
          <internalNodes>0 -1 317 0.0122592058</internalNodes>
          <leafValues>0.0882408619 -0.292308241</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rects>
        <_>8 3 5 12 -1.</_>
        <_>8 7 5 4 3.</_>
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
        <_>7 6 21 5 -1.</_>
        <_>14 6 7 5 3.</_>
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
        <_>2 7 21 12 -1.</_>
        <_>2 11 21 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 15 1 -1.</_>
        <_>5 6 5 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>21 12 6 4 -1.</_>
        <_>23 12 2 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 14 24 10 -1.</_>
        <_>3 19 24 5 2.</_>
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
        <_>12 3 3 7 -1.</_>
        <_>13 3 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 2 18 15 -1.</_>
        <_>9 7 18 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 4 6 8 -1.</_>
        <_>5 4 2 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 13 6 5 -1.</_>
        <_>23 13 3 5 2.</_>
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
        <_>3 0 23 9 -1.</_>
        <_>3 3 23 3 3.</_>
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
        <_>0 7 12 1 -1.</_>
        <_>6 7 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 1 24 -1.</_>
        <_>10 12 1 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 5 27 4 -1.</_>
        <_>9 5 9 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 2 17 9 -1.</_>
        <_>2 5 17 3 3.</_>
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
        <_>15 7 12 1 -1.</_>
        <_>21 7 6 1 2.</_>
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
        <_>15 16 3 8 -1.</_>
        <_>15 20 3 4 2.</_>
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
        <_>17 15 3 8 -1.</_>
        <_>17 19 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 3 18 10 -1.</_>
        <_>7 3 6 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 2 12 6 -1.</_>
        <_>16 5 12 3 2.</_>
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
        <_>17 9 2 6 -1.</_>
        <_>17 11 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 6 7 12 -1.</_>
        <_>11 10 7 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 14 17 6 -1.</_>
        <_>5 16 17 2 3.</_>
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
        <_>16 4 12 7 -1.</_>
        <_>20 4 4 7 3.</_>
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
        <_>19 12 9 5 -1.</_>
        <_>22 12 3 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 12 22 -1.</_>
        <_>16 2 4 22 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 4 7 -1.</_>
        <_>25 8 2 7 2.</_>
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
        <_>10 2 2 8 -1.</_>
        <_>10 6 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 15 9 5 -1.</_>
        <_>6 15 3 5 3.</_>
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
        <_>12 4 3 5 -1.</_>
        <_>13 4 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 12 20 -1.</_>
        <_>6 0 6 20 2.</_>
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
        <_>4 19 20 3 -1.</_>
        <_>4 20 20 1 3.</_>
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
        <_>11 0 5 8 -1.</_>
        <_>11 4 5 4 2.</_>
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
        <_>5 18 18 3 -1.</_>
        <_>5 19 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 15 7 6 -1.</_>
        <_>17 18 7 3 2.</_>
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
        <_>9 4 11 10 -1.</_>
        <_>9 9 11 5 2.</_>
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
        <_>8 9 14 10 -1.</_>
        <_>15 9 7 10 2.</_>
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
        <_>8 9 2 4 -1.</_>
        <_>8 11 2 2 2.</_>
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
        <_>0 4 27 3 -1.</_>
        <_>9 4 9 3 3.</_>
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
        <_>20 9 6 6 -1.</_>
        <_>23 9 3 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 2 2 6 -1.</_>
        <_>15 5 2 3 2.</_>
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
        <_>11 3 3 10 -1.</_>
        <_>12 3 1 10 3.</_>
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
        <_>1 15 15 2 -1.</_>
        <_>1 16 15 1 2.</_>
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
        <_>1 20 10 3 -1.</_>
        <_>6 20 5 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 0 24 22 -1.</_>
        <_>9 0 8 22 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 14 6 -1.</_>
        <_>8 8 14 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 14 8 2 -1.</_>
        <_>21 14 4 2 2.</_>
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
        <_>22 17 6 1 -1.</_>
        <_>24 17 2 1 3.</_>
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
        <_>1 14 4 2 -1.</_>
        <_>1 14 2 1 2.</_>
        <_>3 15 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 3 8 -1.</_>
        <_>12 16 3 4 2.</_>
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
        <_>12 7 3 9 -1.</_>
        <_>12 10 3 3 3.</_>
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
        <_>0 9 2 8 -1.</_>
        <_>1 9 1 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 20 17 2 -1.</_>
        <_>2 21 17 1 2.</_>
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
        <_>10 7 3 7 -1.</_>
        <_>11 7 1 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 14 9 -1.</_>
        <_>9 11 14 3 3.</_>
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
        <_>27 2 1 2 -1.</_>
        <_>27 3 1 1 2.</_>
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
        <_>14 16 2 8 -1.</_>
        <_>14 20 2 4 2.</_>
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
        <_>9 1 9 6 -1.</_>
        <_>9 3 9 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 2 5 12 -1.</_>
        <_>12 8 5 6 2.</_>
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
        <_>22 2 6 19 -1.</_>
        <_>24 2 2 19 3.</_>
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
        <_>11 17 3 4 -1.</_>
        <_>11 19 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 14 8 4 -1.</_>
        <_>4 14 4 2 2.</_>
        <_>8 16 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 0 14 24 -1.</_>
        <_>6 12 14 12 2.</_>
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
        <_>5 2 12 8 -1.</_>
        <_>9 2 4 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 4 16 20 -1.</_>
        <_>16 4 8 20 2.</_>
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
        <_>20 18 4 4 -1.</_>
        <_>22 18 2 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 16 4 -1.</_>
        <_>12 11 8 2 2.</_>
        <_>20 13 8 2 2.</_>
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
        <_>10 3 11 12 -1.</_>
        <_>10 7 11 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 9 6 8 -1.</_>
        <_>5 9 3 4 2.</_>
        <_>8 13 3 4 2.</_>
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
        <_>9 9 2 1 -1.</_>
        <_>10 9 1 1 2.</_>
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
        <_>15 3 3 10 -1.</_>
        <_>16 3 1 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 14 2 2 -1.</_>
        <_>25 14 1 1 2.</_>
        <_>26 15 1 1 2.</_>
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
        <_>11 22 4 2 -1.</_>
        <_>11 23 4 1 2.</_>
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
        <_>15 6 9 3 -1.</_>
        <_>18 6 3 3 3.</_>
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
        <_>2 9 26 6 -1.</_>
        <_>2 11 26 2 3.</_>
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
        <_>4 7 24 6 -1.</_>
        <_>12 7 8 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 16 18 8 -1.</_>
        <_>10 20 18 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 18 1 6 -1.</_>
        <_>12 21 1 3 2.</_>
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
        <_>0 1 9 8 -1.</_>
        <_>3 1 3 8 3.</_>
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
        <_>5 15 19 9 -1.</_>
        <_>5 18 19 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 16 3 2 -1.</_>
        <_>13 17 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 22 22 -1.</_>
        <_>0 0 11 11 2.</_>
        <_>11 11 11 11 2.</_>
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
        <_>14 3 3 8 -1.</_>
        <_>15 3 1 8 3.</_>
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
        <_>15 19 9 3 -1.</_>
        <_>15 20 9 1 3.</_>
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
        <_>5 17 6 4 -1.</_>
        <_>8 17 3 4 2.</_>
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
        <_>25 3 3 12 -1.</_>
        <_>25 7 3 4 3.</_>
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
        <_>24 15 4 4 -1.</_>
        <_>24 15 2 2 2.</_>
        <_>26 17 2 2 2.</_>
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
        <_>1 13 9 3 -1.</_>
        <_>4 13 3 3 3.</_>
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
        <_>10 8 8 6 -1.</_>
        <_>10 10 8 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 24 7 -1.</_>
        <_>8 2 8 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 14 6 -1.</_>
        <_>7 1 7 6 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 19 12 3 -1.</_>
        <_>9 20 12 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 3 3 13 -1.</_>
        <_>21 3 1 13 3.</_>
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
        <_>8 2 14 6 -1.</_>
        <_>8 5 14 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 17 4 5 -1.</_>
        <_>20 17 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 4 1 -1.</_>
        <_>2 0 2 1 2.</_>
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
        <_>17 10 10 9 -1.</_>
        <_>22 10 5 9 2.</_>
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
        <_>5 5 21 2 -1.</_>
        <_>12 5 7 2 3.</_>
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
        <_>12 8 7 6 -1.</_>
        <_>12 11 7 3 2.</_>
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
        <_>1 7 2 7 -1.</_>
        <_>2 7 1 7 2.</_>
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
        <_>15 22 2 2 -1.</_>
        <_>15 23 2 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 3 7 3 -1.</_>
        <_>0 4 7 1 3.</_>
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
        <_>6 0 15 4 -1.</_>
        <_>6 2 15 2 2.</_>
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
        <_>15 10 2 1 -1.</_>
        <_>16 10 1 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 6 4 -1.</_>
        <_>1 9 3 2 2.</_>
        <_>4 11 3 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 6 11 10 -1.</_>
        <_>2 11 11 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 22 1 -1.</_>
        <_>16 7 11 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 16 4 4 -1.</_>
        <_>8 16 2 2 2.</_>
        <_>10 18 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 3 1 -1.</_>
        <_>14 7 1 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 10 8 1 -1.</_>
        <_>19 10 4 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 2 18 16 -1.</_>
        <_>11 2 6 16 3.</_>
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
        <_>0 0 2 2 -1.</_>
        <_>0 1 2 1 2.</_>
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
        <_>0 0 6 12 -1.</_>
        <_>0 4 6 4 3.</_>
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
        <_>1 14 3 2 -1.</_>
        <_>2 14 1 2 3.</_>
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
        <_>0 21 1 3 -1.</_>
        <_>0 22 1 1 3.</_>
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
        <_>22 0 6 9 -1.</_>
        <_>22 3 6 3 3.</_>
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
        <_>10 20 9 3 -1.</_>
        <_>10 21 9 1 3.</_>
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
        <_>0 0 28 18 -1.</_>
        <_>0 6 28 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 8 6 -1.</_>
        <_>7 4 8 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 13 22 -1.</_>
        <_>7 13 13 11 2.</_>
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
        <_>0 0 12 3 -1.</_>
        <_>6 0 6 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 12 2 4 -1.</_>
        <_>26 12 1 2 2.</_>
        <_>27 14 1 2 2.</_>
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
        <_>8 16 12 6 -1.</_>
        <_>8 18 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 19 16 3 -1.</_>
        <_>3 20 16 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>17 0 6 14 -1.</_>
        <_>17 7 6 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 24 3 -1.</_>
        <_>3 10 24 1 3.</_>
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
        <_>15 5 1 9 -1.</_>
        <_>15 8 1 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 2 16 12 -1.</_>
        <_>3 6 16 4 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 11 2 5 -1.</_>
        <_>25 11 1 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 9 24 6 -1.</_>
        <_>8 9 8 6 3.</_>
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
        <_>2 0 22 2 -1.</_>
        <_>2 1 22 1 2.</_>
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
        <_>0 10 2 11 -1.</_>
        <_>1 10 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 4 11 8 -1.</_>
        <_>9 8 11 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 16 12 2 -1.</_>
        <_>19 16 4 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 16 2 6 -1.</_>
        <_>15 18 2 2 3.</_>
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
        <_>12 3 4 4 -1.</_>
        <_>12 5 4 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 10 26 14 -1.</_>
        <_>0 10 13 7 2.</_>
        <_>13 17 13 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>23 8 4 4 -1.</_>
        <_>23 8 2 2 2.</_>
        <_>25 10 2 2 2.</_>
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
        <_>7 2 21 6 -1.</_>
        <_>7 4 21 2 3.</_>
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
        <_>5 4 12 5 -1.</_>
        <_>9 4 4 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>7 2 8 18 -1.</_>
        <_>11 2 4 18 2.</_>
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
        <_>8 21 10 2 -1.</_>
        <_>8 21 5 1 2.</_>
        <_>13 22 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 7 10 2 -1.</_>
        <_>5 7 5 1 2.</_>
        <_>10 8 5 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>19 10 3 5 -1.</_>
        <_>20 10 1 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 8 26 1 -1.</_>
        <_>13 8 13 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 2 21 15 -1.</_>
        <_>6 7 21 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 8 8 15 -1.</_>
        <_>3 13 8 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 5 3 13 -1.</_>
        <_>17 5 1 13 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 18 18 3 -1.</_>
        <_>4 19 18 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 12 26 4 -1.</_>
        <_>1 14 26 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 12 1 4 -1.</_>
        <_>12 14 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 8 6 6 -1.</_>
        <_>11 8 2 6 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 17 13 3 -1.</_>
        <_>6 18 13 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>25 6 3 16 -1.</_>
        <_>25 14 3 8 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>15 4 13 20 -1.</_>
        <_>15 14 13 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 16 9 6 -1.</_>
        <_>18 19 9 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 21 9 1 -1.</_>
        <_>19 21 3 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 15 12 2 -1.</_>
        <_>11 15 6 1 2.</_>
        <_>17 16 6 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 15 2 6 -1.</_>
        <_>9 17 2 2 3.</_>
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
        <_>19 15 1 8 -1.</_>
        <_>19 19 1 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 10 16 6 -1.</_>
        <_>5 12 16 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 10 9 14 -1.</_>
        <_>10 17 9 7 2.</_>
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
        <_>1 11 4 3 -1.</_>
        <_>3 11 2 3 2.</_>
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
        <_>16 22 2 2 -1.</_>
        <_>16 23 2 1 2.</_>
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
        <_>18 19 2 3 -1.</_>
        <_>18 20 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 6 1 16 -1.</_>
        <_>0 14 1 8 2.</_>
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
        <_>16 11 4 5 -1.</_>
        <_>18 11 2 5 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 14 6 6 -1.</_>
        <_>20 17 6 3 2.</_>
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
        <_>12 3 6 11 -1.</_>
        <_>14 3 2 11 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 2 26 10 -1.</_>
        <_>13 2 13 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 8 11 2 -1.</_>
        <_>1 9 11 1 2.</_>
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
        <_>13 7 3 2 -1.</_>
        <_>14 7 1 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 10 6 -1.</_>
        <_>10 2 10 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>8 6 19 18 -1.</_>
        <_>8 15 19 9 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 13 12 11 -1.</_>
        <_>15 13 4 11 3.</_>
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
        <_>2 19 6 4 -1.</_>
        <_>5 19 3 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 17 21 2 -1.</_>
        <_>12 17 7 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>6 1 12 6 -1.</_>
        <_>6 3 12 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 9 10 -1.</_>
        <_>21 14 3 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>20 8 2 10 -1.</_>
        <_>21 8 1 10 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 0 27 8 -1.</_>
        <_>9 0 9 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 9 21 15 -1.</_>
        <_>1 14 21 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>26 1 2 4 -1.</_>
        <_>26 3 2 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 14 5 3 -1.</_>
        <_>13 15 5 1 3.</_>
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
        <_>12 9 6 6 -1.</_>
        <_>12 11 6 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 1 9 15 -1.</_>
        <_>0 6 9 5 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 11 10 1 -1.</_>
        <_>17 11 5 1 2.</_>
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
        <_>26 14 2 4 -1.</_>
        <_>26 14 1 2 2.</_>
        <_>27 16 1 2 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 6 25 2 -1.</_>
        <_>1 7 25 1 2.</_>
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
        <_>3 5 21 10 -1.</_>
        <_>10 5 7 10 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>12 7 16 9 -1.</_>
        <_>20 7 8 9 2.</_>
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
        <_>12 8 15 3 -1.</_>
        <_>17 8 5 3 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>2 11 6 7 -1.</_>
        <_>4 11 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 21 16 3 -1.</_>
        <_>13 21 8 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 15 6 7 -1.</_>
        <_>18 15 2 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>1 11 6 6 -1.</_>
        <_>1 11 3 3 2.</_>
        <_>4 14 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 8 9 8 -1.</_>
        <_>8 8 3 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 16 4 6 -1.</_>
        <_>11 18 4 2 3.</_>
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
        <_>19 1 6 3 -1.</_>
        <_>22 1 3 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>9 5 1 14 -1.</_>
        <_>9 12 1 7 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>24 13 2 6 -1.</_>
        <_>24 13 1 3 2.</_>
        <_>25 16 1 3 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>10 0 8 6 -1.</_>
        <_>10 3 8 3 2.</_>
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
        <_>11 7 8 17 -1.</_>
        <_>15 7 4 17 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>0 4 28 12 -1.</_>
        <_>14 4 14 12 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>22 20 6 1 -1.</_>
        <_>25 20 3 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 3 2 11 -1.</_>
        <_>15 3 1 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>14 14 4 4 -1.</_>
        <_>14 14 2 2 2.</_>
        <_>16 16 2 2 2.</_>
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
        <_>12 9 10 2 -1.</_>
        <_>17 9 5 2 2.</_>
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
        <_>20 16 8 8 -1.</_>
        <_>20 20 8 4 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>18 14 3 8 -1.</_>
        <_>19 14 1 8 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>16 13 12 7 -1.</_>
        <_>20 13 4 7 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 7 2 3 -1.</_>
        <_>13 8 2 1 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>13 6 2 6 -1.</_>
        <_>13 8 2 2 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>11 1 1 12 -1.</_>
        <_>11 5 1 4 3.</_>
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
        <_>5 6 4 11 -1.</_>
        <_>7 6 2 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>4 0 21 23 -1.</_>
        <_>11 0 7 23 3.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 5 15 3 -1.</_>
        <_>10 5 5 3 3.</_>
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
        <_>0 7 4 11 -1.</_>
        <_>2 7 2 11 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>5 11 18 6 -1.</_>
        <_>14 11 9 6 2.</_>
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
        <_>9 0 18 1 -1.</_>
        <_>18 0 9 1 2.</_>
      </rects>
      <tilted>0</tilted></_>
    <_>
      <rects>
        <_>3 9 2 7 -1.</_>
        <_>4 9 1 7 2.</_>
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
        <_>7 5 21 16 -1.</_>
        <_>14 5 7 16 3.</_>
      </rects>
      <tilted>0</tilted></_>
  </features>
</cascade>
</opencv_storage>
