<GDAL_WMS>
  <Service name="TMS">
    <ServerUrl>http://127.0.0.1:1/tiles/${z}/${x}/${y}.png</ServerUrl>
  </Service>
  <DataWindow>
    <UpperLeftX>0</UpperLeftX>
    <UpperLeftY>256</UpperLeftY>
    <LowerRightX>256</LowerRightX>
    <LowerRightY>0</LowerRightY>
    <TileLevel>0</TileLevel>
    <TileCountX>1</TileCountX>
    <TileCountY>1</TileCountY>
    <YOrigin>top</YOrigin>
  </DataWindow>
  <BlockSizeX>256</BlockSizeX>
  <BlockSizeY>256</BlockSizeY>
  <BandsCount>3</BandsCount>
</GDAL_WMS>
